#include "replan/session/title_card.h"

#include <filesystem>

#include "replan/session/scene.h"

namespace replan::session {

std::string paneLabel(const RunSpec& spec, size_t pane) {
  const PaneSpec& p = spec.panes.at(pane);
  const PlannerInfo* info = p.info();
  std::string s = std::to_string(pane + 1) + " " + (info ? info->name : p.planner);
  std::string params;
  for (const auto& [id, value] : p.params()) params += (params.empty() ? "" : ", ") + id + " " + formatValue(value);
  return params.empty() ? s : s + " (" + params + ")";
}

TitleCard titleCardOf(const Playback& playback) {
  const RunSpec& spec = playback.spec();
  TitleCard card;
  card.title = !spec.title.empty() ? spec.title
               : !spec.file.empty() ? std::filesystem::path(spec.file).stem().string()
                                    : std::string("Lesson");
  const Grid& w = spec.world;
  const std::string mapName = spec.mapPath.empty() ? std::string("inline map")
                                                   : std::filesystem::path(spec.mapPath).filename().string();
  card.lines.push_back(mapName + ", " + std::to_string(w.width()) + "x" + std::to_string(w.height()) + ", " +
                       (w.connectivity() == Connectivity::Four ? "4" : "8") + "-connected; " +
                       (spec.navigation.knownWorld ? "known world"
                                                   : "unknown world, sensor radius " +
                                                         std::to_string(spec.navigation.sensorRadius)));
  for (size_t i = 0; i < spec.panes.size(); ++i) card.lines.push_back(paneLabel(spec, i));
  card.caption = playback.caption();
  return card;
}

}  // namespace replan::session
