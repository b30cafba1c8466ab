// A lesson's caption: one line of text in a strip over the panes, drawn the
// same by the GUI and `replan-cli render --lesson`. A line too wide for the
// strip is drawn smaller (down to 70% of the ui font size) and then cut
// with "...".
#pragma once

#include <imgui.h>

#include <string>

#include "replan/render/draw.h"

namespace replan::render {

// Height of the caption strip for a style (also when the caption is empty,
// so the panes do not jump when captions come and go).
float captionHeight(const DrawStyle& style);

// The line as drawn in `width` pixels at `fontSize`: the text, or its
// longest prefix that fits followed by "...".
std::string fitCaption(const std::string& text, float width, const DrawStyle& style, float fontSize);

// Draws the strip (the theme's title-bar colour) and the text, centred, into
// `strip`; returns the font size used (0 for an empty caption).
float drawCaption(ImDrawList* dl, const Rect& strip, const std::string& text, const DrawStyle& style);

}  // namespace replan::render
