#include "replan/planner.h"

namespace replan {

std::string_view statusName(Status s) {
  switch (s) {
    case Status::Idle: return "idle";
    case Status::Searching: return "searching";
    case Status::Found: return "found";
    case Status::Partial: return "partial";
    case Status::NoPath: return "no-path";
  }
  return "?";
}

std::string_view eventName(EventType t) {
  switch (t) {
    case EventType::SearchStarted: return "search-started";
    case EventType::Expanded: return "expanded";
    case EventType::Generated: return "generated";
    case EventType::HeuristicUpdated: return "heuristic-updated";
    case EventType::PathFound: return "path-found";
    case EventType::NoPath: return "no-path";
  }
  return "?";
}

Status Planner::run() {
  while (!isDone(status_) && status_ != Status::Idle) step();
  return status_;
}

double Planner::pathCost() const {
  const std::vector<Cell> p = path();
  if (p.empty()) return kInf;
  double cost = 0.0;
  for (size_t i = 1; i < p.size(); ++i) cost += problem_.grid->edgeCost(p[i - 1], p[i]);
  return cost;
}

void Planner::moveStart(Point s) { problem_.start = s; }

void Planner::cellsChanged(std::span<const Cell>) {}

void Planner::reset(const Problem& problem) {
  problem_ = problem;
  stats_ = {};
  events_.clear();
  startSearch();
}

void Planner::replan() { startSearch(); }

void Planner::allCellFlags(std::span<uint8_t> out) const {
  for (size_t c = 0; c < out.size(); ++c) out[c] = cellFlags(static_cast<Cell>(c));
}

void Planner::moveGoal(Point g) {
  Problem p = problem_;
  p.goal = g;
  reset(p);
}

std::vector<Event> Planner::takeEvents() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

}  // namespace replan
