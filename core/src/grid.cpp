#include "replan/grid.h"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace replan {

namespace {
char dirLetter(Dir d) { return "ULDR"[static_cast<int>(d)]; }

// The diagonal between two perpendicular cardinal directions.
Dir diagonalOf(Dir a, Dir b) {
  auto is = [&](Dir x, Dir y) { return (a == x && b == y) || (a == y && b == x); };
  if (is(Dir::Up, Dir::Left)) return Dir::UpLeft;
  if (is(Dir::Left, Dir::Down)) return Dir::DownLeft;
  if (is(Dir::Down, Dir::Right)) return Dir::DownRight;
  return Dir::UpRight;
}
bool perpendicular(Dir a, Dir b) { return (static_cast<int>(a) + static_cast<int>(b)) % 2 == 1; }
}  // namespace

std::array<Dir, 8> NeighborOrder::all() const {
  // Cardinals in the given order, then the diagonal between each cardinal and
  // the next one (U,L,D,R -> UL,DL,DR,UR); diagonals not formed that way
  // follow in the fixed order UL, DL, DR, UR.
  std::array<Dir, 8> out{};
  std::array<bool, 8> used{};
  size_t n = 0;
  for (Dir d : cardinal) out[n++] = d;
  for (size_t i = 0; i < 4; ++i) {
    const Dir a = cardinal[i], b = cardinal[(i + 1) % 4];
    if (!perpendicular(a, b)) continue;
    const Dir d = diagonalOf(a, b);
    if (!used[static_cast<size_t>(d)]) { used[static_cast<size_t>(d)] = true; out[n++] = d; }
  }
  for (Dir d : {Dir::UpLeft, Dir::DownLeft, Dir::DownRight, Dir::UpRight})
    if (!used[static_cast<size_t>(d)]) out[n++] = d;
  return out;
}

NeighborOrder NeighborOrder::parse(const std::string& s) {
  if (s.size() != 4) throw std::invalid_argument("neighbour order must be a permutation of U, L, D, R (e.g. ULDR)");
  NeighborOrder o;
  std::array<bool, 4> seen{};
  for (size_t i = 0; i < 4; ++i) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(s[i])));
    int d = -1;
    for (int k = 0; k < 4; ++k)
      if (dirLetter(static_cast<Dir>(k)) == c) d = k;
    if (d < 0 || seen[static_cast<size_t>(d)])
      throw std::invalid_argument("neighbour order must be a permutation of U, L, D, R (e.g. ULDR)");
    seen[static_cast<size_t>(d)] = true;
    o.cardinal[i] = static_cast<Dir>(d);
  }
  return o;
}

std::string NeighborOrder::str() const {
  std::string s;
  for (Dir d : cardinal) s += dirLetter(d);
  return s;
}

Grid::Grid(int width, int height, Connectivity connectivity)
    : width_(width), height_(height), connectivity_(connectivity) {
  if (width < 1 || height < 1)
    throw GridError("grid size " + std::to_string(width) + "x" + std::to_string(height) + " must be at least 1x1");
  if (width > kMaxSide || height > kMaxSide)
    throw GridError("grid size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds the limit of " +
                    std::to_string(kMaxSide) + "x" + std::to_string(kMaxSide));
  blocked_.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  cost_.assign(blocked_.size(), 1);
}

void Grid::clear() {
  std::fill(blocked_.begin(), blocked_.end(), 0);
  std::fill(cost_.begin(), cost_.end(), 1);
  weightedCells_ = 0;
}

void Grid::setCost(Cell c, uint8_t cost) {
  uint8_t& k = cost_[static_cast<size_t>(c)];
  weightedCells_ += (cost > 1) - (k > 1);
  k = cost;
  blocked_[static_cast<size_t>(c)] = cost == 0 ? 1 : 0;
}

int Grid::minCost() const {
  if (unitCosts()) return 1;
  // In blocks, stopping at the first block with a cost-1 cell: searches ask
  // for it on every reset, and nearly every terrain map has plain cells.
  constexpr size_t kBlock = 1024;
  int lowest = 256;
  for (size_t b = 0; b < cost_.size() && lowest > 1; b += kBlock) {
    const size_t end = std::min(cost_.size(), b + kBlock);
    uint8_t m = 255;
    for (size_t i = b; i < end; ++i) m = std::min(m, static_cast<uint8_t>(cost_[i] - 1));  // blocked 0 wraps to 255
    lowest = std::min(lowest, int{m} + 1);
  }
  return lowest;  // some cell costs > 1, so one is free
}

int Grid::blockedCount() const {
  return static_cast<int>(std::count(blocked_.begin(), blocked_.end(), uint8_t{1}));
}

double Grid::moveCost(Point p, Dir d) const {
  const size_t di = static_cast<size_t>(d);
  const int nx = p.x + kDirDx[di], ny = p.y + kDirDy[di];
  if (!passable(nx, ny)) return 0.0;
  if (di < 4 && unitCosts()) return 1.0;
  const int source = blocked(p) ? 1 : cost(p);
  if (di < 4) return (source + cost(index(nx, ny))) / 2.0;
  if (connectivity_ != Connectivity::Eight) return 0.0;
  // No corner cutting: both orthogonal cells passed must be free.
  if (!passable(nx, p.y) || !passable(p.x, ny)) return 0.0;
  if (unitCosts()) return kSqrt2;
  const int sum = source + cost(index(nx, ny)) + cost(index(nx, p.y)) + cost(index(p.x, ny));
  return kSqrt2 * (sum / 4.0);
}

double Grid::moveCost(Cell c, Dir d) const { return moveCost(point(c), d); }

double Grid::edgeCost(Cell a, Cell b) const {
  const Point pa = point(a), pb = point(b);
  const int dx = pb.x - pa.x, dy = pb.y - pa.y;
  for (size_t d = 0; d < 8; ++d)
    if (kDirDx[d] == dx && kDirDy[d] == dy) return moveCost(pa, static_cast<Dir>(d));
  return 0.0;
}

}  // namespace replan
