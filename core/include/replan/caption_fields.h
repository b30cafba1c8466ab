// Live values in lesson captions: "{pane1.expanded}", "{pane2.cost}",
// "{pane3.searches}", "{pane1.name}" ... stand for pane 1's expansions so
// far, pane 2's trajectory cost, and so on, filled in whenever the caption is
// shown, so a caption never quotes a stale number. "{{" and "}}" are literal
// braces. The lesson reader rejects any other {...} (an unknown field, a pane
// the lesson does not have) with file:line; the session layer fills them
// (session::fillCaption) from the panes' counters at the moment they show.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace replan {

// The fields a placeholder may name, and what they show (README: Lessons).
struct CaptionField {
  const char* name;
  const char* meaning;
};
inline constexpr CaptionField kCaptionFields[] = {
    {"name", "the planner's display name"},
    {"planner", "the planner's registry id"},
    {"expanded", "cells expanded so far, over every search"},
    {"searches", "searches so far (the first and every replan or repair)"},
    {"moves", "agent moves so far"},
    {"cost", "trajectory cost so far"},
    {"steps", "expansion steps the pane has made (a lesson's at_step)"},
    {"status", "the pane's status words (\"moving\", \"repairing\", ...)"},
};

// "" when every {...} of `text` is {paneN.FIELD} with 1 <= N <= panes and a
// field of kCaptionFields (or a {{ / }} brace); else the first problem, e.g.
// "unknown placeholder {pane1.cells} (fields: name, planner, ...)".
std::string captionPlaceholderError(std::string_view text, size_t panes);

// `text` with every valid placeholder replaced by value(pane index from 0,
// field) and {{ / }} by single braces; anything else is kept as written.
std::string fillCaptionFields(std::string_view text,
                              const std::function<std::string(size_t pane, std::string_view field)>& value);

}  // namespace replan
