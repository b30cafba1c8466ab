// replan-cli paint-terrain: repaints the free cells of a MovingAI map with
// seeded blobs of terrain costs (paintTerrainBlobs) and saves the .map with
// its .costs file together. Walls stay walls and nothing becomes blocked, so
// every .scen query of the map still fits the painted one.
#include <iostream>

#include "args.h"
#include "commands.h"
#include "load.h"
#include "output.h"
#include "replan/generators.h"
#include "replan/map_io.h"

namespace replan::cli {

namespace {

// X.map -> X.costs; any other name gets ".costs" appended.
std::string costsPathFor(const std::string& mapPath) {
  const std::string ext = ".map";
  if (mapPath.size() > ext.size() && mapPath.compare(mapPath.size() - ext.size(), ext.size(), ext) == 0)
    return mapPath.substr(0, mapPath.size() - ext.size()) + ".costs";
  return mapPath + ".costs";
}

}  // namespace

int cmdPaintTerrain(int argc, char** argv) {
  Args args("paint-terrain",
            "Paints the free cells of a MovingAI .map with seeded blobs of terrain costs 2..7 and writes the painted\n"
            "map and its costs file together (both or neither).");
  args.required("map", "FILE", "MovingAI .map file to paint (its walls are kept)")
      .required("out", "FILE.map", "painted map; its costs file is FILE.costs next to it")
      .optional("seed", "N", "the same seed and map give the same painting everywhere", "1")
      .optional("coverage", "F", "fraction of the free cells painted (about)", "0.35")
      .optional("max-radius", "R", "largest blob radius in cells (0: a sixteenth of the shorter side)", "0");
  addCostsOption(args);
  args.note("Letters: . 1 (plain), g 2 (grass), s 3 (sand), m 4 (mud), f 5 (forest), r 6 (rubble), w 7 (water),\n"
            "@ 0 (wall); further letters for other costs of an input painted with --costs. Prints the files and\n"
            "the number of painted cells on stdout.\n"
            "Example: replan-cli paint-terrain --map den520d.map --seed 1 --out den520d-terrain.map");
  return runCommand(args, argc, argv, [&] {
    const uint64_t seed = static_cast<uint64_t>(args.integer("seed", 0, 1LL << 62));
    TerrainBlobOptions options;
    options.coverage = args.number("coverage", 0.0, 1.0);
    options.maxRadius = static_cast<int>(args.integer("max-radius", 0, Grid::kMaxSide));
    const std::string out = args.str("out");
    const std::string costsOut = costsPathFor(out);
    Grid grid = loadMapOf(args, Connectivity::Eight);
    const size_t painted = paintTerrainBlobs(grid, seed, options);
    saveMap(out, costsOut, grid, defaultTerrainPalette());
    print("wrote %s and %s: %zu of %lld cells painted\n", out.c_str(), costsOut.c_str(), painted,
          static_cast<long long>(grid.cellCount()));
    return 0;
  });
}

}  // namespace replan::cli
