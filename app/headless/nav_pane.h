// One pane of a run for the render tests: a session::RunSession (pane i of a
// session::RunSpec), stepped by expansion (step()). `replan-cli render` and
// the GUI play their panes through session::Playback.
#pragma once

#include "replan/session/run_session.h"

namespace replan::headless {

using NavPane = session::RunSession;

}  // namespace replan::headless
