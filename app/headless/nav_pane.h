// One pane of an exported run (`replan-cli render`, the render tests): a
// render::RunSession, stepped by expansion (step()), its scene drawn after
// every few steps and its highlights cleared after every frame. The GUI runs
// through the same session, so an export shows what the GUI shows.
#pragma once

#include "replan/render/run_session.h"

namespace replan::headless {

using NavPane = render::RunSession;

}  // namespace replan::headless
