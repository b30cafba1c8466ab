// The autosave of unsaved changes: <configDir>/autosave.map with its .info
// (the map's own path, start, goal, connectivity) and, with terrain, .costs.
// The periodic one formats and writes on a worker thread; only the copy of
// the document happens on the UI thread. An autosave that could not be
// restored is never overwritten: the next write sets it aside first.
#pragma once

#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "document.h"
#include "notes.h"

namespace replan::ui {

class Autosave {
 public:
  Autosave(std::string configDir, Notes notes);
  ~Autosave();

  std::string path() const { return configDir_ + "/autosave.map"; }
  bool exists() const;
  // Temporary files of saves that were killed (a crash, a power cut): removed, with a note.
  void removeLeftovers();

  // Written now (after a background write still running). False + error note on failure.
  bool writeNow(const Document& doc, uint64_t serial);
  // The periodic autosave: starts a background write of `doc` when it has
  // edits (`serial`) not autosaved yet and `periodSeconds` have passed; takes
  // a finished write's outcome first.
  void tick(const Document& doc, uint64_t serial, double periodSeconds);
  // Takes a finished background write's outcome.
  void poll();
  // Waits for a background write still running and takes its outcome.
  void settle();
  void remove();
  // Reads the autosave; nullopt + error note when it cannot be read (then it is kept).
  std::optional<Document> restore();

  // What is on disk (the autosave, or a saved or opened file) holds the edits up to `serial`.
  void markSaved(uint64_t serial) { savedSerial_ = serial; }
  const std::string& lastError() const { return lastError_; }
  // UI-thread time of the last background write's start (the grid copy).
  double lastUiMillis() const { return lastUiMillis_; }

 private:
  void write(const Document& doc, uint64_t serial);  // throws on failure
  void startBackground(const Document& doc, uint64_t serial);
  void succeeded() { lastError_.clear(); }
  void failed(const std::string& why);
  void setAsideUnreadable();

  std::string configDir_;
  Notes notes_;
  bool unreadable_ = false;  // its restore failed: the files stay, never overwritten
  std::string lastError_;
  std::future<std::string> job_;             // the background write: its error, empty on success
  std::shared_ptr<struct AutosaveData> data_;  // what it writes (reused: no new pages per autosave)
  uint64_t jobSerial_ = 0;
  uint64_t savedSerial_ = 0;
  double lastUiMillis_ = 0;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace replan::ui
