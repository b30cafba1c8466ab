#include <catch2/catch.hpp>

#include <queue>
#include <vector>

#include "replan/generators.h"

using namespace replan;

namespace {

// Free cells reachable from the first free cell with 4-connected moves,
// and the total number of free cells.
std::pair<int, int> reachableAndFree(const Grid& g) {
  int total = 0;
  Cell first = kNoCell;
  for (Cell c = 0; c < g.cellCount(); ++c)
    if (!g.blocked(c)) {
      ++total;
      if (first == kNoCell) first = c;
    }
  if (first == kNoCell) return {0, 0};
  std::vector<uint8_t> seen(static_cast<size_t>(g.cellCount()), 0);
  std::queue<Cell> q;
  q.push(first);
  seen[static_cast<size_t>(first)] = 1;
  int reached = 0;
  while (!q.empty()) {
    const Point p = g.point(q.front());
    q.pop();
    ++reached;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const int x = p.x + dx[d], y = p.y + dy[d];
      if (!g.passable(x, y) || seen[static_cast<size_t>(g.index(x, y))]) continue;
      seen[static_cast<size_t>(g.index(x, y))] = 1;
      q.push(g.index(x, y));
    }
  }
  return {reached, total};
}

// Edges of the 4-connected free-cell graph; a perfect maze (a tree) has free - 1.
int freeEdges(const Grid& g) {
  int edges = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (g.blocked(x, y)) continue;
      if (g.passable(x + 1, y)) ++edges;
      if (g.passable(x, y + 1)) ++edges;
    }
  return edges;
}

}  // namespace

TEST_CASE("generators are deterministic per seed and differ between seeds") {
  for (GeneratorKind k : {GeneratorKind::Random, GeneratorKind::RecursiveDivision, GeneratorKind::DepthFirst,
                          GeneratorKind::Rooms}) {
    INFO(generatorName(k));
    GeneratorParams p{k, 41, 29, 42, 0.3, Connectivity::Eight};
    const Grid a = generate(p), b = generate(p);
    REQUIRE(a == b);
    p.seed = 43;
    REQUIRE(generate(p) != a);
  }
}

TEST_CASE("generators respect the requested size and connectivity") {
  for (GeneratorKind k : kGeneratorKinds)
    for (auto [w, h] : {std::pair{1, 1}, std::pair{2, 7}, std::pair{16, 16}, std::pair{33, 12}, std::pair{100, 3}}) {
      INFO(generatorName(k) << " " << w << "x" << h);
      const Grid g = generate({k, w, h, 7, 0.25, Connectivity::Four});
      REQUIRE(g.width() == w);
      REQUIRE(g.height() == h);
      REQUIRE(g.connectivity() == Connectivity::Four);
    }
}

TEST_CASE("mazes are perfect: every free cell reachable, exactly one route between cells") {
  for (uint64_t seed : {1ull, 2ull, 42ull, 12345ull})
    for (auto [w, h] : {std::pair{31, 31}, std::pair{40, 25}, std::pair{3, 51}, std::pair{64, 64}}) {
      for (GeneratorKind k : {GeneratorKind::RecursiveDivision, GeneratorKind::DepthFirst}) {
        INFO(generatorName(k) << " seed " << seed << " " << w << "x" << h);
        const Grid g = generate({k, w, h, seed});
        const auto [reached, total] = reachableAndFree(g);
        REQUIRE(total > 0);
        REQUIRE(reached == total);
        REQUIRE(freeEdges(g) == total - 1);  // a tree: no loops
        REQUIRE(!g.blocked(0, 0));           // lattice cells are free
        REQUIRE(g.blocked(1, 1));            // wall posts are blocked
      }
    }
}

TEST_CASE("rooms with doors: every free cell reachable, rooms bounded in size") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const Grid g = roomsWithDoors(60, 45, seed, Connectivity::Four, 3, 10);
    const auto [reached, total] = reachableAndFree(g);
    REQUIRE(reached == total);
    REQUIRE(total > 60 * 45 / 2);  // walls are thin
    REQUIRE(g.blockedCount() > 0);
    // A free 11x11 square would be a room wider than maxRoom: walls cross
    // whole rooms, so any square spanning two rooms contains wall cells.
    bool bigSquare = false;
    for (int y0 = 0; y0 + 11 <= g.height() && !bigSquare; ++y0)
      for (int x0 = 0; x0 + 11 <= g.width() && !bigSquare; ++x0) {
        bool allFree = true;
        for (int y = y0; y < y0 + 11 && allFree; ++y)
          for (int x = x0; x < x0 + 11 && allFree; ++x) allFree = !g.blocked(x, y);
        bigSquare = allFree;
      }
    REQUIRE(!bigSquare);
  }
}

TEST_CASE("random grid density is close to the request and the old generator is unchanged") {
  const Grid g = randomGrid(100, 100, 0.3, 5);
  REQUIRE(g.blockedCount() > 2700);
  REQUIRE(g.blockedCount() < 3300);
  // randomGrid must stay bit-identical (shared seeds in class): first cell of seed 5 via the same Rng rule.
  Rng rng(5);
  REQUIRE(g.blocked(0) == (rng.uniform() < 0.3));
}

TEST_CASE("generator names round-trip") {
  for (GeneratorKind k : kGeneratorKinds) REQUIRE(parseGenerator(generatorName(k)) == k);
  REQUIRE(!parseGenerator("nope"));
}

TEST_CASE("terrain blobs: seeded, costs from the palette, walls untouched, about the coverage asked") {
  const Grid walls = randomGrid(64, 48, 0.2, 7, Connectivity::Eight);
  Grid a = walls, b = walls, c = walls;
  const size_t painted = paintTerrainBlobs(a, 11);
  CHECK(paintTerrainBlobs(b, 11) == painted);
  CHECK(a == b);
  paintTerrainBlobs(c, 12);
  CHECK_FALSE(a == c);
  size_t freeCells = 0, costly = 0;
  std::vector<int> seen(256, 0);
  for (Cell i = 0; i < a.cellCount(); ++i) {
    REQUIRE(a.blocked(i) == walls.blocked(i));
    if (a.blocked(i)) continue;
    ++freeCells;
    REQUIRE(a.cost(i) <= 7);
    if (a.cost(i) > 1) ++costly;
    ++seen[a.cost(i)];
  }
  CHECK(costly == painted);
  CHECK(painted >= static_cast<size_t>(0.35 * static_cast<double>(freeCells)));
  CHECK(painted <= static_cast<size_t>(0.6 * static_cast<double>(freeCells)));
  for (int cost = 2; cost <= 7; ++cost) CHECK(seen[static_cast<size_t>(cost)] > 0);

  // Blobs, not speckle: most painted cells have a painted 4-neighbour of the same cost.
  size_t alone = 0;
  for (Cell i = 0; i < a.cellCount(); ++i) {
    if (a.blocked(i) || a.cost(i) == 1) continue;
    const Point p = a.point(i);
    bool twin = false;
    for (const Point d : {Point{1, 0}, Point{-1, 0}, Point{0, 1}, Point{0, -1}}) {
      const Point q{p.x + d.x, p.y + d.y};
      twin = twin || (a.inBounds(q) && a.cost(q) == a.cost(i));
    }
    alone += twin ? 0 : 1;
  }
  CHECK(alone * 10 < painted);

  TerrainBlobOptions one;
  one.costs = {9};
  one.coverage = 0.1;
  Grid d = walls;
  paintTerrainBlobs(d, 3, one);
  for (Cell i = 0; i < d.cellCount(); ++i)
    if (!d.blocked(i)) REQUIRE((d.cost(i) == 1 || d.cost(i) == 9));

  one.costs = {1};
  CHECK_THROWS_AS(paintTerrainBlobs(d, 3, one), std::invalid_argument);
  one.costs = {};
  CHECK_THROWS_AS(paintTerrainBlobs(d, 3, one), std::invalid_argument);
  Grid full(4, 4);
  for (Cell i = 0; i < full.cellCount(); ++i) full.setBlocked(i, true);
  CHECK(paintTerrainBlobs(full, 1) == 0);
}
