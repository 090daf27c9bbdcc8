// Orderings of goals as open paths (the robot does not return). Input: a
// symmetric matrix of path lengths (metres, +inf = unreachable). `start`:
// the index the path must begin at, or -1 for a free start.
//
//  - mst_walk: preorder walk of the minimum spanning tree (Prim's tree from
//    the start; children nearest first), the classic 2-approximation;
//  - prim_order: the order in which Prim's algorithm adds the vertices;
//  - dgsp: Double Greedy Shortest Path. At the current point A the edge to
//    A's nearest unvisited B is "potentially optimal"; an edge A->B "must be
//    taken" when A is B's nearest among A and the unvisited (B would
//    otherwise be left stranded). Must-take edges win (shortest first);
//    otherwise the nearest. Free start: from vertex 0;
//  - brute_force_dgsp: DGSP from every start, the shortest kept;
//  - exact_path: Held-Karp dynamic programming, O(2^n n^2), n <= 13;
//  - improve_path: 2-opt + Or-opt (segments 1..3, both directions) until no
//    move gains; never returns a longer path than its input;
//  - best_path: exact for n <= 13, else local search from every DGSP start
//    and the MST walk, the shortest kept (never longer than brute-force DGSP).
#pragma once

#include <vector>

#include "aimbot/stack/planning/path_distances.hpp"

namespace aimbot::stack::planning {

using Order = std::vector<int>;

double path_length(const DistanceMatrix& d, const Order& order);

Order mst_walk(const DistanceMatrix& d, int start);
Order prim_order(const DistanceMatrix& d, int start);
Order dgsp(const DistanceMatrix& d, int start);
Order brute_force_dgsp(const DistanceMatrix& d, int start);
constexpr int kExactMaxGoals = 13;
Order exact_path(const DistanceMatrix& d, int start);  // AIMBOT_CHECK n <= kExactMaxGoals
Order improve_path(const DistanceMatrix& d, Order order, int start);
// The heuristic alone (what best_path uses beyond 13 goals): 2-opt + Or-opt
// from brute-force DGSP, the MST walk and DGSP from every start (at most 200).
Order local_search_path(const DistanceMatrix& d, int start);
Order best_path(const DistanceMatrix& d, int start);

}  // namespace aimbot::stack::planning
