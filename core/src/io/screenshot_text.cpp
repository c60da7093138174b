#include "vtp/io/screenshot_text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "../support/json_message.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_error.h"
#include "vtp/support/input_limits.h"
#include "vtp/support/json_error_text.h"

namespace vtp {
namespace {

using nlohmann::json;
constexpr const char* kFormat = "vtp-screenshot-text 1";

// A text cut into alternating pieces: runs of other characters and numbers (an optional
// sign, digits, a decimal point, an exponent).
struct Piece {
  bool number = false;
  std::string text;
  double value = 0.0;
};

std::vector<Piece> pieces(const std::string& s) {
  std::vector<Piece> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const bool startsNumber = std::isdigit(static_cast<unsigned char>(s[i])) ||
                              ((s[i] == '-' || s[i] == '.') && i + 1 < s.size() &&
                               std::isdigit(static_cast<unsigned char>(s[i + 1])));
    if (startsNumber) {
      // Decimal only, scanned here: strtod also reads hexadecimal ("0x10" matched "16") and
      // would take more than the documented form.
      const auto digit = [&](std::size_t k) {
        return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]));
      };
      std::size_t k = i + (s[i] == '-' ? 1 : 0);
      while (digit(k))
        ++k;
      if (k < s.size() && s[k] == '.' && digit(k + 1)) {
        ++k;
        while (digit(k))
          ++k;
      }
      if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
        std::size_t e = k + 1;
        if (e < s.size() && (s[e] == '+' || s[e] == '-')) ++e;
        if (digit(e)) {
          k = e;
          while (digit(k))
            ++k;
        }
      }
      const std::string token = s.substr(i, k - i);
      out.push_back({true, token, std::strtod(token.c_str(), nullptr)});
      i = k;
      continue;
    }
    if (out.empty() || out.back().number) out.push_back({false, {}, 0.0});
    out.back().text += s[i++];
  }
  return out;
}

bool sameNumber(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  // An overflowing number ("1e999" reads as infinity) equals only the same infinity: with
  // the relative tolerance, inf - 15.61 <= 1e-6 * inf, and "1e999" matched any number.
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <=
         kTextAbsoluteTolerance + kTextRelativeTolerance * std::max(std::fabs(a), std::fabs(b));
}

bool sameLine(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const std::vector<Piece> pa = pieces(a), pb = pieces(b);
  if (pa.size() != pb.size()) return false;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa[i].number != pb[i].number) return false;
    if (pa[i].number ? !sameNumber(pa[i].value, pb[i].value) : pa[i].text != pb[i].text)
      return false;
  }
  return true;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == '\n')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

std::string boxText(const PixelBox& b) {
  std::string s = "[";  // appended: GCC 12 warns of a false -Wrestrict for "[" + ...
  s += std::to_string(b.left);
  s += ", ";
  s += std::to_string(b.top);
  s += ", ";
  s += std::to_string(b.right);
  s += ", ";
  s += std::to_string(b.bottom);
  s += ']';
  return s;
}

bool nearBox(const PixelBox& a, const PixelBox& b) {
  return std::abs(a.left - b.left) <= kTextBoxTolerance &&
         std::abs(a.top - b.top) <= kTextBoxTolerance &&
         std::abs(a.right - b.right) <= kTextBoxTolerance &&
         std::abs(a.bottom - b.bottom) <= kTextBoxTolerance;
}

// The pixels two boxes share.
long overlapArea(const PixelBox& a, const PixelBox& b) {
  const long w = std::min(a.right, b.right) - std::max(a.left, b.left);
  const long h = std::min(a.bottom, b.bottom) - std::max(a.top, b.top);
  return w > 0 && h > 0 ? w * h : 0;
}

// A label's box trimmed to its letters: a label starts with spaces that keep it off its
// marker ("  focus"), which cover nothing.
std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(' ');
  return a == std::string::npos ? std::string() : s.substr(a);
}

}  // namespace

std::string screenshotTextPath(const std::string& pngPath) {
  std::string base = pngPath;
  if (base.size() >= 4) {
    std::string ext = base.substr(base.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png") base.resize(base.size() - 4);
  }
  return base + ".text.json";
}

void writeScreenshotText(const std::string& path, const ScreenshotText& text) {
  writeFileAtomically(path, screenshotTextBytes(text));
}

std::string screenshotTextBytes(const ScreenshotText& text) {
  json texts = json::array();
  for (const ShownText& t : text.texts) {
    json e = {{"kind", t.kind}, {"text", t.text}};
    if (t.box) e["box"] = {t.box->left, t.box->top, t.box->right, t.box->bottom};
    texts.push_back(std::move(e));
  }
  const json j = {{"format", kFormat}, {"size", {text.width, text.height}}, {"texts", texts}};
  return j.dump(2) + "\n";
}

ScreenshotText readScreenshotText(const std::string& path) {
  const std::string bytes = readInputFile(path, "screenshot text", kMaxJsonBytes);
  auto fail = [&](const std::string& what) -> void { throw InputError(path + ": " + what); };
  json j;
  if (const auto d = jsonNestedTooDeep(bytes)) fail("not JSON: " + *d);
  if (const auto u = jsonNumberOutOfRange(bytes)) fail(*u);
  std::string duplicate;
  try {
    j = detail::parseJsonOnce(bytes, duplicate);
  } catch (const json::exception& e) {
    fail("not JSON: " + detail::jsonMessage(e));
  }
  // A second "format" (or any key) silently replaced the first: the message then said
  // "format must be ..." of a file whose first format was right (the sixth hostile campaign).
  if (!duplicate.empty()) fail(duplicate + " (which one is meant?)");
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
    fail("not a screenshot text file (\"format\" must be \"" + std::string(kFormat) + "\")");
  ScreenshotText out;
  const json& size = j.value("size", json());
  // Positive and within the images' limit (input_limits.h; a size of [-1, -1] was read, then
  // reported as a text difference, the hostile campaign).
  const auto side = [](const json& v) {
    return v.is_number_integer() && v.get<long long>() >= 1 &&
           v.get<long long>() <= static_cast<long long>(kMaxImageSide);
  };
  if (!size.is_array() || size.size() != 2 || !side(size[0]) || !side(size[1]))
    fail("\"size\" must be [width, height], each from 1 to " + std::to_string(kMaxImageSide));
  out.width = size[0].get<int>();
  out.height = size[1].get<int>();
  const json& texts = j.value("texts", json());
  if (!texts.is_array()) fail("\"texts\" must be an array");
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const json& t = texts[i];
    if (!t.is_object() || !t.contains("kind") || !t["kind"].is_string() || !t.contains("text") ||
        !t["text"].is_string())
      fail("texts[" + std::to_string(i) + "] must be {\"kind\": string, \"text\": string}");
    ShownText shown{t["kind"].get<std::string>(), t["text"].get<std::string>(), std::nullopt};
    if (t.contains("box")) {
      const json& b = t["box"];
      const bool integers =
          b.is_array() && b.size() == 4 && std::all_of(b.begin(), b.end(), [](const json& v) {
            return v.is_number_integer() && v.get<std::int64_t>() >= -100000 &&
                   v.get<std::int64_t>() <= 100000;
          });
      if (!integers || b[0].get<int>() > b[2].get<int>() || b[1].get<int>() > b[3].get<int>())
        fail("texts[" + std::to_string(i) +
             "].box must be [left, top, right, bottom], whole pixels, left <= right, top <= "
             "bottom");
      shown.box = PixelBox{b[0].get<int>(), b[1].get<int>(), b[2].get<int>(), b[3].get<int>()};
    }
    out.texts.push_back(std::move(shown));
  }
  return out;
}

namespace {

// Two texts agree when their kinds and every line do (sameLine: numbers within tolerance).
bool sameText(const ShownText& a, const ShownText& b) {
  if (a.kind != b.kind) return false;
  const std::vector<std::string> la = lines(a.text), lb = lines(b.text);
  if (la.size() != lb.size()) return false;
  for (std::size_t k = 0; k < la.size(); ++k)
    if (!sameLine(la[k], lb[k])) return false;
  return true;
}

// The pairs (output index, baseline index) of a longest common subsequence of agreeing
// texts, in order; positional pairs when the lists are too long for the table (a hostile
// sidecar of a million texts).
std::vector<std::pair<std::size_t, std::size_t>> alignedTexts(const std::vector<ShownText>& o,
                                                              const std::vector<ShownText>& b) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const std::size_t n = o.size(), m = b.size();
  if (n * m > 4'000'000) {
    for (std::size_t i = 0; i < std::min(n, m); ++i)
      if (sameText(o[i], b[i])) pairs.emplace_back(i, i);
    return pairs;
  }
  // len[i][j]: the common subsequence of o[i..] and b[j..].
  std::vector<std::uint32_t> len((n + 1) * (m + 1), 0);
  auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return len[i * (m + 1) + j]; };
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      at(i, j) = sameText(o[i], b[j]) ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
  for (std::size_t i = 0, j = 0; i < n && j < m;) {
    if (sameText(o[i], b[j]) && at(i, j) == at(i + 1, j + 1) + 1) {
      pairs.emplace_back(i++, j++);
    } else if (at(i + 1, j) >= at(i, j + 1)) {
      ++i;
    } else {
      ++j;
    }
  }
  return pairs;
}

}  // namespace

std::vector<std::string> compareScreenshotText(const ScreenshotText& output,
                                               const ScreenshotText& baseline) {
  std::vector<std::string> diffs;
  if (output.width != baseline.width || output.height != baseline.height)
    diffs.push_back("size " + std::to_string(output.width) + "x" + std::to_string(output.height) +
                    " where the baseline has " + std::to_string(baseline.width) + "x" +
                    std::to_string(baseline.height));
  // Output text i against baseline text j: its lines, then its position (the legend's box
  // once: its entries share it, and one entry more moved it for all of them).
  bool legendMoved = false;
  auto comparePair = [&](std::size_t i, std::size_t j) {
    const ShownText& o = output.texts[i];
    const ShownText& b = baseline.texts[j];
    const std::string where = "text " + std::to_string(i + 1) + " (" + b.kind + ")";
    if (o.kind != b.kind) {
      diffs.push_back(where + ": a " + o.kind + " " + quoted(o.text) + " where the baseline has " +
                      quoted(b.text));
      return;
    }
    const std::vector<std::string> lo = lines(o.text), lb = lines(b.text);
    const std::size_t before = diffs.size();
    for (std::size_t k = 0; k < std::max(lo.size(), lb.size()); ++k) {
      const std::string* x = k < lo.size() ? &lo[k] : nullptr;
      const std::string* y = k < lb.size() ? &lb[k] : nullptr;
      if (x != nullptr && y != nullptr && sameLine(*x, *y)) continue;
      const std::string line = where + ", line " + std::to_string(k + 1) + ": ";
      if (x == nullptr)
        diffs.push_back(line + "missing; the baseline has " + quoted(*y));
      else if (y == nullptr)
        diffs.push_back(line + quoted(*x) + " is not in the baseline");
      else
        diffs.push_back(line + quoted(*x) + " where the baseline has " + quoted(*y));
    }
    if (diffs.size() > before) return;  // a changed text: its new box is no news
    if (b.box && !o.box)
      diffs.push_back(where + " " + quoted(b.text) + ": no position where the baseline has " +
                      boxText(*b.box));
    else if (b.box && !nearBox(*o.box, *b.box) && !(b.kind == "legend" && legendMoved)) {
      diffs.push_back(where + " " + quoted(b.text) + ": drawn at " + boxText(*o.box) +
                      " where the baseline has " + boxText(*b.box) +
                      (b.kind == "legend" ? " (the legend's box, shared by its entries)" : ""));
      legendMoved = legendMoved || b.kind == "legend";
    }
  };
  // The texts that agree are aligned first (a longest common subsequence), so that one text
  // more or less is one difference: matched by position, an extra legend entry made every
  // later text a difference (a new user's camera shots: 37). Between two aligned texts, the
  // others pair by position (a changed text is one difference, with both versions), and
  // what is left over is extra or missing.
  std::vector<std::pair<std::size_t, std::size_t>> aligned =
      alignedTexts(output.texts, baseline.texts);
  aligned.emplace_back(output.texts.size(), baseline.texts.size());  // the end
  std::size_t i = 0, j = 0;
  for (const auto& [ai, aj] : aligned) {
    for (; i < ai && j < aj; ++i, ++j)
      comparePair(i, j);
    for (; i < ai; ++i)
      diffs.push_back("text " + std::to_string(i + 1) + " (" + output.texts[i].kind + ") " +
                      quoted(output.texts[i].text) + " is not in the baseline");
    for (; j < aj; ++j)
      diffs.push_back("baseline text " + std::to_string(j + 1) + " (" + baseline.texts[j].kind +
                      ") " + quoted(baseline.texts[j].text) + " is missing");
    if (ai < output.texts.size()) comparePair(ai, aj);  // agreeing text: its position
    i = ai + 1;
    j = aj + 1;
  }
  return diffs;
}

std::vector<std::string> screenshotLayoutProblems(const ScreenshotText& shot) {
  std::vector<std::string> problems;
  auto isLabel = [](const ShownText& t) { return t.kind == "label" || t.kind == "caption"; };
  std::vector<const ShownText*> labels, overlays;
  for (const ShownText& t : shot.texts) {
    if (!t.box) continue;
    (isLabel(t) ? labels : overlays).push_back(&t);
  }
  const PixelBox image{0, 0, shot.width, shot.height};
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const ShownText& a = *labels[i];
    const std::string name = a.kind + " " + quoted(trimmed(a.text)) + " " + boxText(*a.box);
    const long area = overlapArea(*a.box, *a.box);
    if (area == 0) continue;  // nothing drawn
    if (overlapArea(*a.box, image) < area) problems.push_back(name + " runs off the image");
    bool legendNamed = false;  // the legend's entries share one box: named once
    for (const ShownText* o : overlays) {
      if (overlapArea(*a.box, *o->box) == 0 || (o->kind == "legend" && legendNamed)) continue;
      legendNamed = legendNamed || o->kind == "legend";
      problems.push_back(
          name + " lies under the " +
          (o->kind == "legend" ? std::string("legend") : o->kind + " " + quoted(trimmed(o->text))) +
          " " + boxText(*o->box));
    }
    for (std::size_t k = i + 1; k < labels.size(); ++k)
      if (overlapArea(*a.box, *labels[k]->box) > 0)
        problems.push_back(name + " overlaps " + labels[k]->kind + " " +
                           quoted(trimmed(labels[k]->text)) + " " + boxText(*labels[k]->box));
  }
  return problems;
}

}  // namespace vtp
