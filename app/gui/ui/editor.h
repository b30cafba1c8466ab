// Editing the document's cells: brush strokes (walls, erasing, terrain), the
// cell changes of an undo or redo, and the edit serial the autosave follows.
// What the runs must hear of or may refuse comes through the hooks (the App's
// panes); messages, run restarts and start/goal moves stay with the App.
#pragma once

#include <cstdint>
#include <functional>

#include "document.h"
#include "notes.h"

namespace replan::ui {

class Editor {
 public:
  struct Hooks {
    std::function<bool(Point)> refuses;               // a run cannot have a wall put there (its agent)
    std::function<void(Point, uint8_t)> costChanged;  // a cell's true cost changed
  };

  Editor(Document& doc, Hooks hooks, Notes notes);

  // A wall may go on `p`: neither start, goal, nor a run's refusal.
  bool canBlock(Point p) const;
  void setCell(Point p, uint8_t cost);
  // A `brush` x `brush` square around `center`.
  void paintBrush(Point center, uint8_t cost, int brush);
  // The brush along the cells from `from` to `to` (Bresenham: a fast drag leaves no gaps).
  void paintLine(Point from, Point to, uint8_t cost, int brush);
  // An undo (Before) or redo (After) of a cell edit's costs; returns the cells
  // kept free because a wall cannot go there now.
  size_t applyCells(const Edit& e, EditSide side);

  // The document changed: dirty, a new revision and edit serial.
  void markEdited();
  // Another document took its place (opened, restored): a new edit serial.
  void replaced() { ++serial_; }
  uint64_t serial() const { return serial_; }
  // A status note when the undo history dropped its oldest edits (its byte or count cap).
  void noteDroppedHistory();

 private:
  Document& doc_;
  Hooks hooks_;
  Notes notes_;
  uint64_t serial_ = 0;
};

}  // namespace replan::ui
