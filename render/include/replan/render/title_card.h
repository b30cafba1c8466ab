// A lesson's title card (session::TitleCard) drawn as a box over the panes:
// the title large, the map and the panes, the first caption and a hint, all
// centred. The GUI and `replan-cli render --lesson` draw the same card.
#pragma once

#include <imgui.h>

#include "replan/render/draw.h"
#include "replan/session/title_card.h"

namespace replan::render {

// Draws the card centred in `area` (a box of at most 80% of it); returns the box.
Rect drawTitleCard(ImDrawList* dl, const Rect& area, const session::TitleCard& card, const DrawStyle& style);

}  // namespace replan::render
