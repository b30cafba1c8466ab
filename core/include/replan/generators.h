// Seeded world generators. The same seed gives the same grid on every
// machine (own PRNG, no std:: distributions).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "replan/grid.h"
#include "replan/terrain_costs.h"

namespace replan {

// splitmix64: small, fast, and identical everywhere.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0,1)
  int below(int n) { return static_cast<int>(next() % static_cast<uint64_t>(n)); }               // [0,n)

 private:
  uint64_t state_;
};

// Each cell blocked with probability `density`.
Grid randomGrid(int width, int height, double density, uint64_t seed,
                Connectivity connectivity = Connectivity::Eight);

// Perfect mazes (exactly one route between any two free cells) on the lattice
// of even coordinates: cells at (even x, even y), walls at odd x or odd y.
// Corridors are one cell wide and every free cell is reachable from every
// other one, also in a 4-connected grid. When a side is even, its last
// row/column is left blocked.
Grid recursiveDivisionMaze(int width, int height, uint64_t seed, Connectivity connectivity = Connectivity::Eight);
Grid depthFirstMaze(int width, int height, uint64_t seed, Connectivity connectivity = Connectivity::Eight);

// Rectangular rooms separated by one-cell walls, each wall with one door, so
// every free cell is reachable. Rooms are at least `minRoom` cells on a side
// (when the grid allows) and split until no side exceeds `maxRoom`.
Grid roomsWithDoors(int width, int height, uint64_t seed, Connectivity connectivity = Connectivity::Eight,
                    int minRoom = 3, int maxRoom = 10);

// Terrain blobs: organic patches of costly cells painted over the free cells
// of a grid (walls are never touched, so nothing becomes blocked and every
// path stays open). Each blob grows from a random free cell by adding random
// free neighbours of the cells it holds (4-connected), up to a random size
// for radius minRadius..maxRadius, and takes one cost of `costs`; later blobs
// paint over earlier ones. Blobs are added until about `coverage` of the free
// cells are painted (or too many blobs found no room).
struct TerrainBlobOptions {
  std::vector<uint8_t> costs = {2, 3, 4, 5, 6, 7};  // each 2..255
  double coverage = 0.35;
  int minRadius = 1;
  int maxRadius = 0;  // 0: a sixteenth of the shorter side, at least minRadius + 1
};
// Returns how many cells of cost 1 it painted. std::invalid_argument for a
// cost below 2, no costs, a coverage outside [0,1] or bad radii.
size_t paintTerrainBlobs(Grid& grid, uint64_t seed, const TerrainBlobOptions& options = {});

// The letters `replan-cli paint-terrain` writes: ". 1" plain, "g 2" grass,
// "s 3" sand, "m 4" mud, "f 5" forest, "r 6" rubble, "w 7" shallow water,
// "@ 0" wall. Lower case, so no letter is one of MovingAI's (`.` `G` free,
// `@ O T S W` blocked) with another meaning.
TerrainCosts defaultTerrainPalette();

// One table of generators for the GUI and the CLI.
enum class GeneratorKind : uint8_t { Empty, Random, RecursiveDivision, DepthFirst, Rooms };
inline constexpr GeneratorKind kGeneratorKinds[] = {GeneratorKind::Empty, GeneratorKind::Random,
                                                    GeneratorKind::RecursiveDivision, GeneratorKind::DepthFirst,
                                                    GeneratorKind::Rooms};
std::string_view generatorName(GeneratorKind k);   // "empty", "random", "recursive-division", "depth-first", "rooms"
std::string_view generatorLabel(GeneratorKind k);  // for menus: "Recursive-division maze", ...
std::optional<GeneratorKind> parseGenerator(std::string_view name);

struct GeneratorParams {
  GeneratorKind kind = GeneratorKind::Empty;
  int width = 32;
  int height = 32;
  uint64_t seed = 42;
  double density = 0.25;  // Random only
  Connectivity connectivity = Connectivity::Eight;
};
Grid generate(const GeneratorParams& p);

}  // namespace replan
