// `replan-cli render --out`: a folder of PNG frames (no extension, or .png,
// or an existing folder) or one video file (.mp4, .webm, .gif: see
// app/video/video_writer.h). Anything else is an ArgError.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "video_writer.h"

namespace replan::cli {

// nullopt: PNG frames into a folder.
std::optional<video::Format> videoFormatOfOut(const std::string& option, const std::string& target);
// Checks a video target (not a folder) and creates its missing parent
// folders and the temporary files killed exports left beside it; returns it
// absolute. ArgError if it cannot be the target.
std::filesystem::path prepareVideoFile(const std::string& option, const std::string& target);

}  // namespace replan::cli
