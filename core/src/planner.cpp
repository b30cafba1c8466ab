#include "replan/planner.h"

#include "replan/grid_geometry.h"

namespace replan {

std::string_view statusName(Status s) {
  switch (s) {
    case Status::Idle: return "idle";
    case Status::Searching: return "searching";
    case Status::Found: return "found";
    case Status::Partial: return "partial";
    case Status::NoPath: return "no-path";
    case Status::WorkBound: return "work-bound";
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
    case EventType::Scanned: return "scanned";
    case EventType::FrontiersMet: return "frontiers-met";
    case EventType::IterationStarted: return "iteration-started";
    case EventType::SolutionImproved: return "solution-improved";
    case EventType::WorkBoundReached: return "work-bound-reached";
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
  const Grid& g = *problem_.grid;
  for (size_t i = 1; i < p.size(); ++i) {
    const double c = stepCost(g, g.point(p[i - 1]), g.point(p[i]));
    if (c <= 0) return kInf;
    cost += c;
  }
  return cost;
}

Cell Planner::nextCell() const {
  const std::vector<Cell> p = path();
  return p.size() >= 2 ? p[1] : kNoCell;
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
