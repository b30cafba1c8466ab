// Where a part of the App sends what the user should hear about: the status
// line only, the status line and the Log's Messages, or those and stderr in full.
#pragma once

#include <functional>
#include <string>

namespace replan::ui {

struct Notes {
  std::function<void(std::string)> status;  // the status line only
  std::function<void(std::string)> inform;  // status line and Messages
  std::function<void(std::string)> error;   // status line, Messages and stderr
};

}  // namespace replan::ui
