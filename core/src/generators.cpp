#include "replan/generators.h"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace replan {

Grid randomGrid(int width, int height, double density, uint64_t seed, Connectivity connectivity) {
  Grid g(width, height, connectivity);
  Rng rng(seed);
  for (Cell c = 0; c < g.cellCount(); ++c) g.setBlocked(c, rng.uniform() < density);
  return g;
}

namespace {

// Fisher-Yates with our own Rng, so the order is the same everywhere.
template <class T>
void shuffle(std::vector<T>& v, Rng& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<size_t>(rng.below(static_cast<int>(i)))]);
}

// Number of lattice cells along a side: coordinates 0, 2, 4, ... < side.
int latticeCells(int side) { return (side + 1) / 2; }

void blockRect(Grid& g, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) g.setBlocked(Point{x, y}, true);
}

// Recursive division on lattice cells [cx0, cx1] x [cy0, cy1].
void divide(Grid& g, Rng& rng, int cx0, int cy0, int cx1, int cy1) {
  struct Chamber { int cx0, cy0, cx1, cy1; };
  std::vector<Chamber> todo = {{cx0, cy0, cx1, cy1}};
  while (!todo.empty()) {
    const Chamber c = todo.back();
    todo.pop_back();
    const int w = c.cx1 - c.cx0 + 1, h = c.cy1 - c.cy0 + 1;
    if (w < 2 || h < 2) continue;
    const bool vertical = w > h ? true : h > w ? false : rng.below(2) == 0;
    if (vertical) {
      // Wall between lattice columns k and k+1, at grid x = 2k+1; gap at one lattice row.
      const int k = c.cx0 + rng.below(w - 1);
      const int gap = c.cy0 + rng.below(h);
      for (int y = 2 * c.cy0; y <= 2 * c.cy1; ++y)
        if (y != 2 * gap) g.setBlocked(Point{2 * k + 1, y}, true);
      todo.push_back({c.cx0, c.cy0, k, c.cy1});
      todo.push_back({k + 1, c.cy0, c.cx1, c.cy1});
    } else {
      const int k = c.cy0 + rng.below(h - 1);
      const int gap = c.cx0 + rng.below(w);
      for (int x = 2 * c.cx0; x <= 2 * c.cx1; ++x)
        if (x != 2 * gap) g.setBlocked(Point{x, 2 * k + 1}, true);
      todo.push_back({c.cx0, c.cy0, c.cx1, k});
      todo.push_back({c.cx0, k + 1, c.cx1, c.cy1});
    }
  }
}

void blockTrailingLines(Grid& g) {
  if (g.width() % 2 == 0) blockRect(g, g.width() - 1, 0, g.width() - 1, g.height() - 1);
  if (g.height() % 2 == 0) blockRect(g, 0, g.height() - 1, g.width() - 1, g.height() - 1);
}

}  // namespace

Grid recursiveDivisionMaze(int width, int height, uint64_t seed, Connectivity connectivity) {
  Grid g(width, height, connectivity);
  Rng rng(seed);
  // Odd-odd cells are wall posts in every perfect lattice maze.
  for (int y = 1; y < height; y += 2)
    for (int x = 1; x < width; x += 2) g.setBlocked(Point{x, y}, true);
  divide(g, rng, 0, 0, latticeCells(width) - 1, latticeCells(height) - 1);
  blockTrailingLines(g);
  return g;
}

Grid depthFirstMaze(int width, int height, uint64_t seed, Connectivity connectivity) {
  Grid g(width, height, connectivity);
  Rng rng(seed);
  const int cw = latticeCells(width), ch = latticeCells(height);
  // Start all walls, carve passages with an explicit-stack depth-first walk.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) g.setBlocked(Point{x, y}, x % 2 == 1 || y % 2 == 1);
  std::vector<uint8_t> visited(static_cast<size_t>(cw) * ch, 0);
  auto id = [cw](int cx, int cy) { return static_cast<size_t>(cy) * cw + cx; };
  std::vector<std::pair<int, int>> stack;
  const int sx = rng.below(cw), sy = rng.below(ch);
  visited[id(sx, sy)] = 1;
  stack.push_back({sx, sy});
  while (!stack.empty()) {
    const auto [cx, cy] = stack.back();
    int options[4][2];
    int n = 0;
    for (int d = 0; d < 4; ++d) {
      const int nx = cx + kDirDx[static_cast<size_t>(d)], ny = cy + kDirDy[static_cast<size_t>(d)];
      if (nx >= 0 && ny >= 0 && nx < cw && ny < ch && !visited[id(nx, ny)]) {
        options[n][0] = nx;
        options[n][1] = ny;
        ++n;
      }
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int pick = rng.below(n);
    const int nx = options[pick][0], ny = options[pick][1];
    g.setBlocked(Point{cx + nx, cy + ny}, false);  // the wall between (2cx,2cy) and (2nx,2ny)
    visited[id(nx, ny)] = 1;
    stack.push_back({nx, ny});
  }
  blockTrailingLines(g);
  return g;
}

Grid roomsWithDoors(int width, int height, uint64_t seed, Connectivity connectivity, int minRoom, int maxRoom) {
  Grid g(width, height, connectivity);
  Rng rng(seed);
  minRoom = std::max(1, minRoom);
  maxRoom = std::max(minRoom, maxRoom);
  // A wall end touching a free cell outside the room would seal a door there.
  auto freeOutside = [&](int x, int y) { return g.inBounds(x, y) && !g.blocked(x, y); };
  struct Room { int x0, y0, x1, y1; };
  std::vector<Room> todo = {{0, 0, width - 1, height - 1}};
  while (!todo.empty()) {
    const Room r = todo.back();
    todo.pop_back();
    const int w = r.x1 - r.x0 + 1, h = r.y1 - r.y0 + 1;
    const bool canV = w >= 2 * minRoom + 1, canH = h >= 2 * minRoom + 1;
    if ((!canV && !canH) || (w <= maxRoom && h <= maxRoom)) continue;
    const bool vertical = canV && (!canH || w > h || (w == h && rng.below(2) == 0));
    // Candidate wall lines leaving at least minRoom cells on each side.
    std::vector<int> lines;
    const int lo = vertical ? r.x0 + minRoom : r.y0 + minRoom;
    const int hi = vertical ? r.x1 - minRoom : r.y1 - minRoom;
    for (int v = lo; v <= hi; ++v) lines.push_back(v);
    shuffle(lines, rng);
    bool split = false;
    for (int v : lines) {
      if (vertical ? (freeOutside(v, r.y0 - 1) || freeOutside(v, r.y1 + 1))
                   : (freeOutside(r.x0 - 1, v) || freeOutside(r.x1 + 1, v)))
        continue;
      if (vertical) {
        blockRect(g, v, r.y0, v, r.y1);
        g.setBlocked(Point{v, r.y0 + rng.below(h)}, false);
        todo.push_back({r.x0, r.y0, v - 1, r.y1});
        todo.push_back({v + 1, r.y0, r.x1, r.y1});
      } else {
        blockRect(g, r.x0, v, r.x1, v);
        g.setBlocked(Point{r.x0 + rng.below(w), v}, false);
        todo.push_back({r.x0, r.y0, r.x1, v - 1});
        todo.push_back({r.x0, v + 1, r.x1, r.y1});
      }
      split = true;
      break;
    }
    (void)split;
  }
  return g;
}

size_t paintTerrainBlobs(Grid& g, uint64_t seed, const TerrainBlobOptions& o) {
  if (o.costs.empty()) throw std::invalid_argument("paintTerrainBlobs: no costs");
  for (uint8_t c : o.costs)
    if (c < 2) throw std::invalid_argument("paintTerrainBlobs: costs must be 2..255 (0 would block cells, 1 is plain)");
  if (!(o.coverage >= 0.0 && o.coverage <= 1.0)) throw std::invalid_argument("paintTerrainBlobs: coverage outside [0,1]");
  const int maxRadius = o.maxRadius > 0 ? o.maxRadius : std::max(o.minRadius + 1, std::min(g.width(), g.height()) / 16);
  if (o.minRadius < 1 || maxRadius < o.minRadius) throw std::invalid_argument("paintTerrainBlobs: bad blob radii");

  const Cell n = g.cellCount();
  std::vector<Cell> freeCells;
  for (Cell c = 0; c < n; ++c)
    if (!g.blocked(c)) freeCells.push_back(c);
  if (freeCells.empty()) return 0;
  const size_t target = static_cast<size_t>(o.coverage * static_cast<double>(freeCells.size()));
  std::vector<uint32_t> blobOf(static_cast<size_t>(n), 0);  // last blob that painted the cell (0 = none)
  std::vector<Cell> frontier;
  Rng rng(seed);
  size_t painted = 0;
  // A blob that finds no room (a tiny pocket) still counts, so enclosed maps end.
  const uint32_t maxBlobs = static_cast<uint32_t>(64 + 16 * freeCells.size() / (static_cast<size_t>(o.minRadius) * o.minRadius));
  for (uint32_t blob = 1; painted < target && blob <= maxBlobs; ++blob) {
    const int radius = o.minRadius + rng.below(maxRadius - o.minRadius + 1);
    const size_t size = static_cast<size_t>(3.14159 * radius * radius) + 1;
    const uint8_t cost = o.costs[static_cast<size_t>(rng.below(static_cast<int>(o.costs.size())))];
    frontier.assign(1, freeCells[static_cast<size_t>(rng.below(static_cast<int>(freeCells.size())))]);
    blobOf[static_cast<size_t>(frontier[0])] = blob;
    for (size_t grown = 0; grown < size && !frontier.empty(); ++grown) {
      // A random frontier cell joins the blob; its free neighbours join the frontier.
      const size_t pick = static_cast<size_t>(rng.below(static_cast<int>(frontier.size())));
      const Cell c = frontier[pick];
      frontier[pick] = frontier.back();
      frontier.pop_back();
      painted += g.cost(c) == 1 ? 1 : 0;
      g.setCost(c, cost);
      const Point p = g.point(c);
      for (const Point d : {Point{1, 0}, Point{-1, 0}, Point{0, 1}, Point{0, -1}}) {
        const Point q{p.x + d.x, p.y + d.y};
        if (!g.inBounds(q) || g.blocked(q)) continue;
        const Cell qc = g.index(q);
        if (blobOf[static_cast<size_t>(qc)] == blob) continue;
        blobOf[static_cast<size_t>(qc)] = blob;
        frontier.push_back(qc);
      }
    }
  }
  return painted;
}

TerrainCosts defaultTerrainPalette() {
  TerrainCosts palette;
  for (const auto& [letter, cost] : {std::pair{'.', 1}, std::pair{'g', 2}, std::pair{'s', 3}, std::pair{'m', 4},
                                     std::pair{'f', 5}, std::pair{'r', 6}, std::pair{'w', 7}, std::pair{'@', 0}})
    palette.set(letter, static_cast<uint8_t>(cost));
  return palette;
}

std::string_view generatorName(GeneratorKind k) {
  switch (k) {
    case GeneratorKind::Empty: return "empty";
    case GeneratorKind::Random: return "random";
    case GeneratorKind::RecursiveDivision: return "recursive-division";
    case GeneratorKind::DepthFirst: return "depth-first";
    case GeneratorKind::Rooms: return "rooms";
  }
  return "?";
}

std::string_view generatorLabel(GeneratorKind k) {
  switch (k) {
    case GeneratorKind::Empty: return "Empty";
    case GeneratorKind::Random: return "Random obstacles";
    case GeneratorKind::RecursiveDivision: return "Recursive-division maze";
    case GeneratorKind::DepthFirst: return "Depth-first maze";
    case GeneratorKind::Rooms: return "Rooms with doors";
  }
  return "?";
}

std::optional<GeneratorKind> parseGenerator(std::string_view name) {
  for (GeneratorKind k : kGeneratorKinds)
    if (generatorName(k) == name) return k;
  return std::nullopt;
}

Grid generate(const GeneratorParams& p) {
  switch (p.kind) {
    case GeneratorKind::Empty: return Grid(p.width, p.height, p.connectivity);
    case GeneratorKind::Random: return randomGrid(p.width, p.height, p.density, p.seed, p.connectivity);
    case GeneratorKind::RecursiveDivision: return recursiveDivisionMaze(p.width, p.height, p.seed, p.connectivity);
    case GeneratorKind::DepthFirst: return depthFirstMaze(p.width, p.height, p.seed, p.connectivity);
    case GeneratorKind::Rooms: return roomsWithDoors(p.width, p.height, p.seed, p.connectivity);
  }
  return Grid(p.width, p.height, p.connectivity);
}

}  // namespace replan
