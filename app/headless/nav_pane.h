// One pane of an exported run (`replan-cli render`, the render tests): a
// session::RunSession, stepped by expansion (step()), its scene drawn after
// every few steps and its highlights cleared after every frame. The GUI runs
// through the same session, so an export shows what the GUI shows.
#pragma once

#include "replan/session/run_session.h"

namespace replan::headless {

using NavPane = session::RunSession;

}  // namespace replan::headless
