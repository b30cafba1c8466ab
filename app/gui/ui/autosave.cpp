#include "autosave.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "replan/map_io.h"

namespace fs = std::filesystem;

namespace replan::ui {

// What an autosave writes, copied from the document so that a worker thread
// can format and write it while the UI goes on.
struct AutosaveData {
  Grid grid;
  TerrainCosts costs;  // the document's letters (a grid with terrain is written with them)
  std::string documentPath;
  Point start, goal;
  std::string configDir;
  std::string mapPath;
};

namespace {

bool pathExists(const std::string& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

void writeAutosaveFiles(const AutosaveData& d) {
  std::ostringstream map;
  const bool terrain = !d.grid.unitCosts();
  const TerrainCosts letters = terrain ? lettersForGrid(d.grid, d.costs) : TerrainCosts{};
  if (terrain) writeMap(map, d.grid, letters);
  else writeMap(map, d.grid);
  std::ostringstream info;
  info << "path=" << d.documentPath << "\nstart=" << d.start.x << "," << d.start.y << "\ngoal=" << d.goal.x << ","
       << d.goal.y << "\nconnectivity=" << static_cast<int>(d.grid.connectivity()) << "\n";
  if (terrain) info << "terrain=1\n";  // the letters are in <autosave>.costs
  fs::create_directories(d.configDir);
  std::vector<FileWrite> files = {{d.mapPath, map.str()}, {d.mapPath + ".info", info.str()}};
  if (terrain) files.push_back({d.mapPath + ".costs", terrainCostsText(letters)});
  writeFilesTogether(files);
}

}  // namespace

Autosave::Autosave(std::string configDir, Notes notes) : configDir_(std::move(configDir)), notes_(std::move(notes)) {}
Autosave::~Autosave() {
  if (job_.valid()) job_.wait();
}

bool Autosave::exists() const {
  std::error_code ec;
  return fs::exists(path(), ec);
}

void Autosave::removeLeftovers() {
  const auto stale = removeStaleTempFiles(configDir_);
  if (!stale.empty())
    notes_.inform("removed " + std::to_string(stale.size()) + " leftover temporary file(s) of killed saves from " +
                  configDir_);
}

void Autosave::write(const Document& doc, uint64_t serial) {
  settle();
  if (unreadable_) setAsideUnreadable();
  writeAutosaveFiles({doc.grid, doc.costs, doc.path, doc.start, doc.goal, configDir_, path()});
  savedSerial_ = serial;
  last_ = std::chrono::steady_clock::now();
}

bool Autosave::writeNow(const Document& doc, uint64_t serial) {
  try {
    write(doc, serial);
    succeeded();
    return true;
  } catch (const std::exception& e) {
    failed(e.what());
    return false;
  }
}

void Autosave::failed(const std::string& why) {
  // Once per cause: the timer retries every few seconds.
  if (why != lastError_) notes_.error("autosave failed: " + why + "; the unsaved changes are only in this window");
  lastError_ = why;
}

void Autosave::tick(const Document& doc, uint64_t serial, double periodSeconds) {
  poll();
  if (doc.dirty && serial != savedSerial_ &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= periodSeconds) {
    last_ = std::chrono::steady_clock::now();
    // A failure is shown (once per cause); the edits stay, and quitting will not drop them.
    startBackground(doc, serial);
  }
}

// Only the copy of the grid happens on the UI thread (a memcpy: about 10 ms
// at 8192x8192); formatting 64 MB of map text and writing it run on a
// worker, so painting goes on meanwhile.
void Autosave::startBackground(const Document& doc, uint64_t serial) {
  if (job_.valid()) return;  // one at a time; the next tick tries again
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (unreadable_) setAsideUnreadable();
  } catch (const std::exception& e) {
    failed(e.what());
    return;
  }
  // The copy reuses the last one's memory: no page faults for 64 MB of new pages.
  if (!data_) data_ = std::make_shared<AutosaveData>();
  AutosaveData& d = *data_;
  d.grid = doc.grid;
  d.costs = doc.costs;
  d.documentPath = doc.path;
  d.start = doc.start;
  d.goal = doc.goal;
  d.configDir = configDir_;
  d.mapPath = path();
  jobSerial_ = serial;
  job_ = std::async(std::launch::async, [data = data_]() -> std::string {
    try {
      writeAutosaveFiles(*data);
      return {};
    } catch (const std::exception& e) {
      return e.what()[0] ? e.what() : "unknown error";
    }
  });
  lastUiMillis_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void Autosave::poll() {
  if (job_.valid() && job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) settle();
}

void Autosave::settle() {
  if (!job_.valid()) return;
  const std::string error = job_.get();
  if (error.empty()) {
    savedSerial_ = jobSerial_;
    succeeded();
  } else {
    failed(error);
  }
}

void Autosave::setAsideUnreadable() {
  // A new autosave must not overwrite the one that could not be restored.
  fs::path aside;
  for (int i = 1;; ++i) {
    aside = fs::path(configDir_) / ("autosave-unreadable" + (i > 1 ? "-" + std::to_string(i) : "") + ".map");
    if (!pathExists(aside.string()) && !pathExists(aside.string() + ".info")) break;
  }
  for (const std::string& suffix : {std::string(), std::string(".info"), std::string(".costs")}) {
    std::error_code ec;
    if (!pathExists(path() + suffix)) continue;
    fs::rename(path() + suffix, aside.string() + suffix, ec);
    if (ec) throw std::runtime_error("cannot set aside " + path() + suffix + ": " + ec.message());
  }
  unreadable_ = false;
  notes_.inform("the autosave that could not be restored is kept as " + aside.string());
}

void Autosave::remove() {
  settle();  // a write still running would bring the files back
  if (unreadable_) return;  // the user may still want to rescue it by hand
  std::error_code ec;
  fs::remove(path(), ec);
  fs::remove(path() + ".info", ec);
  fs::remove(path() + ".costs", ec);
}

std::optional<Document> Autosave::restore() {
  try {
    requireRegularFile(path());
    if (pathExists(path() + ".info")) requireRegularFile(path() + ".info");
    std::ifstream in(path() + ".info");
    std::string line, original;
    Point s{0, 0}, g{0, 0};
    Connectivity conn = Connectivity::Eight;
    bool terrain = false;
    while (std::getline(in, line)) {
      if (line == "terrain=1") terrain = true;
      if (line.rfind("path=", 0) == 0) original = line.substr(5);
      else if (line.rfind("start=", 0) == 0) std::sscanf(line.c_str() + 6, "%d,%d", &s.x, &s.y);
      else if (line.rfind("goal=", 0) == 0) std::sscanf(line.c_str() + 5, "%d,%d", &g.x, &g.y);
      else if (line == "connectivity=4") conn = Connectivity::Four;
    }
    Document d;
    if (terrain) {
      d.costs = loadTerrainCosts(path() + ".costs");
      d.grid = loadMap(path(), path() + ".costs", conn);
    } else {
      d.grid = loadMap(path(), conn);
    }
    d.start = s;
    d.goal = g;
    placeEndpoints(d.grid, d.start, d.goal);
    d.path = original;
    d.dirty = true;
    return d;
  } catch (const std::exception& e) {
    unreadable_ = true;
    notes_.error(std::string("cannot restore the autosave: ") + e.what() + "; it stays in " + configDir_ +
                 " (offered again at the next start)");
    return std::nullopt;
  }
}

}  // namespace replan::ui
