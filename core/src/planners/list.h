// Every planner, in listing order: one line each. registry.cpp expands this
// list twice (declarations, then the table); a planner's file defines its
// describe function.
REPLAN_PLANNER(describeBfs)
REPLAN_PLANNER(describeDfs)
REPLAN_PLANNER(describeDijkstra)
REPLAN_PLANNER(describeBestFirst)
REPLAN_PLANNER(describeAStar)
REPLAN_PLANNER(describeWeightedAStar)
REPLAN_PLANNER(describeThetaStar)
REPLAN_PLANNER(describeJps)
REPLAN_PLANNER(describeForwardAStar)
REPLAN_PLANNER(describeRtaa)
REPLAN_PLANNER(describeLrta)
REPLAN_PLANNER(describeLpa)
REPLAN_PLANNER(describeDStarLite)
REPLAN_PLANNER(describeIdaStar)
REPLAN_PLANNER(describeBidirBfs)
REPLAN_PLANNER(describeBidirAStar)
