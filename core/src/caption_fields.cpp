#include "replan/caption_fields.h"

#include <algorithm>
#include <charconv>
#include <optional>

namespace replan {

namespace {

struct Placeholder {
  size_t pane = 0;  // from 0
  std::string_view field;
};

bool knownField(std::string_view f) {
  return std::any_of(std::begin(kCaptionFields), std::end(kCaptionFields),
                     [&](const CaptionField& k) { return f == k.name; });
}

// "pane2.cost" -> {1, "cost"}; nullopt if it is not of that shape.
std::optional<Placeholder> parse(std::string_view inner) {
  constexpr std::string_view prefix = "pane";
  const size_t dot = inner.find('.');
  if (inner.substr(0, prefix.size()) != prefix || dot == std::string_view::npos || dot == prefix.size())
    return std::nullopt;
  size_t n = 0;
  const char* first = inner.data() + prefix.size();
  const char* last = inner.data() + dot;
  const auto [end, ec] = std::from_chars(first, last, n);
  if (ec != std::errc() || end != last || n == 0) return std::nullopt;
  return Placeholder{n - 1, inner.substr(dot + 1)};
}

std::string fieldList() {
  std::string s;
  for (const CaptionField& f : kCaptionFields) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

// Walks `text`: literal runs go to `literal`, each {...} to `placeholder`
// (its inner text); false from a callback stops the walk.
template <class Literal, class Hole>
void walk(std::string_view text, Literal&& literal, Hole&& hole) {
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
      literal(std::string_view(&text[i], 1));
      i += 2;
      continue;
    }
    if (c == '{') {
      const size_t close = text.find('}', i + 1);
      if (!hole(text.substr(i, close == std::string_view::npos ? std::string_view::npos : close - i + 1))) return;
      if (close == std::string_view::npos) return;
      i = close + 1;
      continue;
    }
    if (c == '}') {
      if (!hole(text.substr(i, 1))) return;
      ++i;
      continue;
    }
    const size_t next = text.find_first_of("{}", i);
    const size_t end = next == std::string_view::npos ? text.size() : next;
    literal(text.substr(i, end - i));
    i = end;
  }
}

}  // namespace

std::string captionPlaceholderError(std::string_view text, size_t panes) {
  std::string error;
  walk(
      text, [](std::string_view) {},
      [&](std::string_view hole) {
        const std::string shown(hole);
        if (hole.size() < 2 || hole.front() != '{' || hole.back() != '}') {
          error = "unmatched brace in " + shown + " (write {{ or }} for a brace)";
          return false;
        }
        const std::optional<Placeholder> p = parse(hole.substr(1, hole.size() - 2));
        if (!p) {
          error = "unknown placeholder " + shown + " (placeholders are {paneN.FIELD}; fields: " + fieldList() + ")";
          return false;
        }
        if (!knownField(p->field)) {
          error = "unknown placeholder " + shown + " (fields: " + fieldList() + ")";
          return false;
        }
        if (p->pane >= panes) {
          error = "placeholder " + shown + " names pane " + std::to_string(p->pane + 1) + ", but the lesson has " +
                  std::to_string(panes) + (panes == 1 ? " pane" : " panes");
          return false;
        }
        return true;
      });
  return error;
}

std::string fillCaptionFields(std::string_view text,
                              const std::function<std::string(size_t pane, std::string_view field)>& value) {
  std::string out;
  walk(
      text, [&](std::string_view lit) { out += lit; },
      [&](std::string_view hole) {
        std::optional<Placeholder> p;
        if (hole.size() >= 2 && hole.front() == '{' && hole.back() == '}') p = parse(hole.substr(1, hole.size() - 2));
        if (p && knownField(p->field)) out += value(p->pane, p->field);
        else out += hole;
        return true;
      });
  return out;
}

}  // namespace replan
