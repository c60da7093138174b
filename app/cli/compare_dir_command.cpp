#include "compare_dir_command.h"

#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include "compare_command.h"
#include "error_text.h"
#include "exit_codes.h"
#include "vtp/io/screenshot_compare.h"
#include "vtp/io/screenshot_text.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_error.h"

namespace vtp::cli {
namespace {

namespace fs = std::filesystem;

enum class Status { Passed, Different, Missing, New, Error };

const char* statusName(Status s) {
  switch (s) {
    case Status::Passed:
      return "passed";
    case Status::Different:
      return "DIFFERENT";
    case Status::Missing:
      return "MISSING";
    case Status::New:
      return "NEW";
    case Status::Error:
      return "ERROR";
  }
  return "?";
}

struct ShotResult {
  std::string name;
  Status status = Status::Passed;
  std::optional<ScreenshotComparison> comparison;
  std::string message;  // an error, or what is missing
  std::string details;  // vtp compare's lines
};

// The screenshots of a folder: NAME.png, without the difference images NAME.diff.png.
std::vector<std::string> shotNames(const std::string& dir, const char* role, bool mayBeAbsent) {
  if (mayBeAbsent && !fs::exists(dir)) return {};
  if (!fs::is_directory(dir)) throw InputError(std::string(role) + " " + dir + ": not a folder");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (e.path().extension() != ".png") continue;
    // A PNG name whose status cannot be read (a symlink loop) is a shot: it is reported as
    // an error of its own, and the other shots are still compared.
    std::error_code ec;
    if (!e.is_regular_file(ec) && !ec) continue;
    if (f.size() > 9 && f.compare(f.size() - 9, 9, ".diff.png") == 0) continue;
    if (f.size() > 8 && f.compare(f.size() - 8, 8, ".tmp.png") == 0) continue;
    names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The length of the valid UTF-8 sequence at s[i] (1 to 4), or 0 where none starts there
// (a stray continuation byte, an overlong or surrogate form, a cut sequence).
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  const std::size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                        : c >= 0xe0 && c <= 0xef ? 3
                        : c >= 0xf0 && c <= 0xf4 ? 4
                                                 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) & 0xc0) != 0x80) return 0;
  if (n == 3 && ((c == 0xe0 && b(i + 1) < 0xa0) || (c == 0xed && b(i + 1) >= 0xa0))) return 0;
  if (n == 4 && ((c == 0xf0 && b(i + 1) < 0x90) || (c == 0xf4 && b(i + 1) >= 0x90))) return 0;
  return n;
}

// HTML-escaped, and valid UTF-8 as the page declares: a byte that starts no valid sequence,
// and a control character, is shown as U+FFFD (a shot's file name in Latin-1 was written
// raw into the report: the sixth hostile campaign).
std::string html(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8Length(s, i);
    const char c = s[i];
    if (n == 0 || (n == 1 && static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') ||
        c == 0x7f) {
      o += "&#xFFFD;";
      ++i;
      continue;
    }
    if (n > 1) {
      o.append(s, i, n);
      i += n;
      continue;
    }
    ++i;
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// A path as the report (in reportDir) links to it.
// A relative URL to the file: its path percent-encoded (a shot named "a#b" or "p%41" linked
// to "a" or "pA": another picture; the fifth campaign), then HTML-escaped.
std::string link(const fs::path& file, const fs::path& reportDir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(file, ec);
  const fs::path rel = fs::relative(abs, fs::absolute(reportDir, ec), ec);
  const std::string path = (ec || rel.empty() ? abs : rel).generic_string();
  std::string url;
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      url += c;
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", u);
      url += hex;
    }
  }
  return html(url);
}

std::string reportPage(const std::vector<ShotResult>& results, const CompareDirOptions& o,
                       const ImageCompareOptions& options) {
  const fs::path reportDir =
      fs::path(o.report).parent_path().empty() ? fs::path(".") : fs::path(o.report).parent_path();
  std::map<Status, int> counts;
  for (const auto& r : results)
    ++counts[r.status];
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<title>Screenshot report: "
    << html(o.outputs) << "</title>\n<style>\n"
    << "body{font:14px/1.45 system-ui,sans-serif;margin:0;background:#f4f5f7;color:#1d2330}\n"
       "header{background:#1d2330;color:#fff;padding:16px 24px}\n"
       "header h1{margin:0 0 4px;font-size:20px}\n"
       "header p{margin:0;color:#c9cfdb}\n"
       ".shot{background:#fff;margin:16px 24px;padding:12px 16px;border-radius:6px;"
       "border-left:6px solid #2e7d32}\n"
       ".shot.bad{border-left-color:#c62828}\n"
       ".shot h2{font-size:16px;margin:0 0 6px}\n"
       ".badge{display:inline-block;padding:1px 8px;border-radius:10px;font-size:12px;"
       "font-weight:600;margin-left:8px;vertical-align:middle;color:#fff;background:#2e7d32}\n"
       ".bad .badge{background:#c62828}\n"
       "pre{background:#f4f5f7;padding:8px;overflow-x:auto;margin:6px 0}\n"
       ".images{display:flex;gap:12px;flex-wrap:wrap}\n"
       ".images figure{margin:0;flex:0 1 calc(33% - 8px);min-width:240px}\n"
       ".images img{width:100%;border:1px solid #ccd;image-rendering:pixelated}\n"
       "figcaption{font-size:12px;color:#556}\n"
       "details{margin-top:4px}\n"
    << "</style></head><body>\n<header><h1>Screenshot report</h1><p>" << results.size()
    << " shots: " << counts[Status::Passed] << " passed, " << counts[Status::Different]
    << " different, " << counts[Status::Missing] << " missing, " << counts[Status::New] << " new, "
    << counts[Status::Error] << " errors. Baselines " << html(o.baselines) << ", outputs "
    << html(o.outputs) << ". Score: the largest share of "
    << "changed pixels in a " << options.window << " &times; " << options.window
    << " window (channel tolerance " << options.tolerance << "), bound " << options.bound
    << " %; text compared exactly.</p></header>\n";
  // Failures first, then the passes (folded).
  std::vector<const ShotResult*> order;
  for (const auto& r : results)
    if (r.status != Status::Passed) order.push_back(&r);
  for (const auto& r : results)
    if (r.status == Status::Passed) order.push_back(&r);
  for (const ShotResult* r : order) {
    const bool bad = r->status != Status::Passed;
    h << "<section class=\"shot" << (bad ? " bad" : "") << "\" id=\"" << html(r->name) << "\"><h2>"
      << html(r->name) << "<span class=\"badge\">" << statusName(r->status) << "</span></h2>\n";
    if (!r->message.empty()) h << "<p>" << html(r->message) << "</p>\n";
    if (!r->details.empty()) h << "<pre>" << html(r->details) << "</pre>\n";
    const fs::path base = fs::path(o.baselines) / (r->name + ".png");
    const fs::path out = fs::path(o.outputs) / (r->name + ".png");
    const fs::path diff = fs::path(o.outputs) / (r->name + ".diff.png");
    auto figure = [&](const fs::path& p, const char* caption) {
      std::error_code ec;
      if (!fs::exists(p, ec)) return;
      h << "<figure><a href=\"" << link(p, reportDir) << "\"><img loading=\"lazy\" src=\""
        << link(p, reportDir) << "\" alt=\"" << caption << "\"></a><figcaption>" << caption
        << "</figcaption></figure>\n";
    };
    if (bad) {
      h << "<div class=\"images\">";
      figure(base, "baseline");
      figure(out, "output");
      figure(diff, "difference (changes in heat colours, boxed in magenta)");
      h << "</div>\n";
    } else {
      h << "<details><summary>images</summary><div class=\"images\">";
      figure(base, "baseline");
      figure(out, "output");
      h << "</div></details>\n";
    }
    h << "</section>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

// A shot's PNG and its sidecar over the baseline's, both or neither: a sidecar that could
// not be replaced (an immutable file) left the new PNG beside the old sidecar, a mismatched
// pair, and the message did not say so (the fourth hostile campaign). Both are written
// first; the old PNG is kept under a second name (a hard link) until the sidecar is in.
void updateShot(const fs::path& png, const fs::path& basePng, const std::optional<fs::path>& text,
                const fs::path& baseText) {
  AtomicFile image(basePng.string());
  const std::string pngBytes = readInputFile(png.string(), "screenshot");
  image.write(pngBytes.data(), pngBytes.size());
  std::optional<AtomicFile> sidecar;
  if (text) {
    sidecar.emplace(baseText.string());
    const std::string textBytes = readInputFile(text->string(), "screenshot text");
    sidecar->write(textBytes.data(), textBytes.size());
  }
  std::string keptName = ".";  // appended: GCC 12 warns of a false -Wrestrict for "." + ...
  keptName += basePng.filename().string();
  keptName += ".old";
  keptName += std::to_string(::getpid());
  const fs::path old = basePng.parent_path() / keptName;
  std::error_code ec;
  fs::remove(old, ec);
  const bool kept = ::link(basePng.c_str(), old.c_str()) == 0;
  image.commit();
  try {
    if (sidecar) sidecar->commit();
  } catch (const InputError& e) {
    if (kept)
      fs::rename(old, basePng, ec);
    else
      fs::remove(basePng, ec);
    throw InputError(std::string(e.what()) + "; " + basePng.string() +
                     (ec ? " could not be put back: " + ec.message() : " was left as it was"));
  }
  if (kept) fs::remove(old, ec);
  // A shot without a sidecar: the baseline's old one described another picture (the next
  // comparison failed on its texts: the fifth hostile campaign).
  if (!text) fs::remove(baseText, ec);
}

}  // namespace

int runCompareDir(const CompareDirOptions& o, std::ostream& out, std::ostream& err) {
  try {
    ImageCompareOptions options;
    if (o.bound) options.bound = *o.bound;
    if (o.tolerance) options.tolerance = *o.tolerance;
    if (o.window) options.window = *o.window;
    // No baselines yet (a new suite): every output is new; --update creates the folder.
    const std::vector<std::string> baselines = shotNames(o.baselines, "baselines", true);
    const std::vector<std::string> outputs = shotNames(o.outputs, "outputs", false);
    // The report is not one of the files it reports on (a --report onto a baseline replaced
    // it with HTML): every PNG and sidecar of both folders is an input.
    if (!o.report.empty()) {
      std::vector<std::string> inputs;
      for (const auto& [folder, names] :
           {std::pair{&o.baselines, &baselines}, std::pair{&o.outputs, &outputs}})
        for (const std::string& name : *names) {
          const std::string png = (fs::path(*folder) / (name + ".png")).string();
          inputs.push_back(png);
          inputs.push_back(screenshotTextPath(png));
          inputs.push_back((fs::path(*folder) / (name + ".diff.png")).string());
        }
      requireOutputPath(o.report, "--report", inputs);
    }
    if (fs::exists(o.baselines) && fs::equivalent(o.baselines, o.outputs))
      throw InputError("the baselines and the outputs are the same folder " + o.baselines);
    if (baselines.empty() && outputs.empty())
      throw InputError("neither " + o.baselines + " nor " + o.outputs + " holds a PNG file");

    std::vector<ShotResult> results;
    for (const std::string& name : baselines) {
      ShotResult r;
      r.name = name;
      const fs::path base = fs::path(o.baselines) / (name + ".png");
      const fs::path output = fs::path(o.outputs) / (name + ".png");
      const fs::path diff = fs::path(o.outputs) / (name + ".diff.png");
      std::error_code ec;
      fs::remove(diff, ec);
      if (!fs::exists(output, ec) && !ec) {
        r.status = Status::Missing;
        r.message = "no output " + output.string() + " (the shot was not rendered, or failed)";
      } else {
        try {
          // The difference image only for a shot that differs (each PNG read once).
          r.comparison =
              compareScreenshot(output.string(), base.string(), options, diff.string(), true, true);
          std::ostringstream lines;
          printComparison(*r.comparison, options, base.string(), lines);
          r.details = lines.str();
          if (!r.comparison->passed) r.status = Status::Different;
        } catch (const std::exception& e) {
          r.status = Status::Error;
          r.message = errorText(e);
        }
      }
      results.push_back(std::move(r));
    }
    for (const std::string& name : outputs) {
      if (std::binary_search(baselines.begin(), baselines.end(), name)) continue;
      ShotResult r;
      r.name = name;
      r.status = o.allowNew ? Status::Passed : Status::New;
      r.message = "no baseline " + (fs::path(o.baselines) / (name + ".png")).string() +
                  (o.allowNew ? " (allowed by --allow-new)" : "");
      const fs::path output = fs::path(o.outputs) / (name + ".png");
      std::error_code ec;
      (void)fs::status(output, ec);
      if (ec) {  // a symlink loop, a name that cannot be resolved
        r.status = Status::Error;
        r.message = "output image " + output.string() + ": cannot be read (" + ec.message() + ")";
      }
      results.push_back(std::move(r));
    }

    int failed = 0;
    for (const ShotResult& r : results) {
      out << statusName(r.status) << "  " << r.name;
      if (r.comparison) {
        std::ostringstream score;
        score.precision(3);
        score << r.comparison->pixels.score;
        out << "  score " << score.str() << " %";
        if (!r.comparison->textPassed) out << ", text differs";
      }
      if (!r.message.empty()) out << "  " << r.message;
      out << '\n';
      if (r.status != Status::Passed) ++failed;
      if (r.status == Status::Different && !r.details.empty()) {
        std::istringstream lines(r.details);
        for (std::string line; std::getline(lines, line);)
          out << "    " << line << '\n';
      }
    }
    const bool anyError = std::any_of(results.begin(), results.end(), [](const ShotResult& r) {
      return r.status == Status::Error;
    });
    // Shots without a baseline that --allow-new lets pass are counted apart: they were
    // counted as matching (a mistyped baselines folder: "1 of 1 shots match").
    const auto allowedNew = std::count_if(results.begin(), results.end(), [](const ShotResult& r) {
      return r.status == Status::Passed && !r.comparison;
    });
    out << results.size() - failed - static_cast<std::size_t>(allowedNew) << " of "
        << results.size() << " shots match";
    if (allowedNew > 0) out << ", " << allowedNew << " new (allowed by --allow-new)";
    std::error_code absent;
    if (!fs::exists(o.baselines, absent) && !absent)
      out << "; the baselines folder " << o.baselines << " does not exist";
    if (!o.report.empty()) {
      writeFileAtomically(o.report, reportPage(results, o, options));
      out << "; report " << o.report;
    }
    out << '\n';

    if (o.update) {
      int updated = 0;
      std::error_code ec;
      fs::create_directories(o.baselines, ec);
      for (const ShotResult& r : results) {
        if (r.status != Status::Different && r.status != Status::New) continue;
        const fs::path output = fs::path(o.outputs) / (r.name + ".png");
        const fs::path base = fs::path(o.baselines) / (r.name + ".png");
        const fs::path text = screenshotTextPath(output.string());
        updateShot(output, base,
                   fs::exists(text, ec) ? std::optional<fs::path>(text) : std::nullopt,
                   screenshotTextPath(base.string()));
        out << "updated " << base.string() << '\n';
        ++updated;
      }
      const bool unresolved = std::any_of(results.begin(), results.end(), [](const ShotResult& r) {
        return r.status == Status::Missing || r.status == Status::Error;
      });
      out << updated << (updated == 1 ? " baseline" : " baselines") << " updated\n";
      if (anyError) return kExitError;
      return unresolved ? kExitDifferent : kExitOk;
    }
    // An unreadable PNG or sidecar is an error (exit 2, as documented), not a difference;
    // stderr says so too (the per-shot lines are on stdout).
    if (anyError) {
      err << "vtp compare-dir: "
          << std::count_if(results.begin(), results.end(),
                           [](const ShotResult& r) { return r.status == Status::Error; })
          << " shot(s) could not be compared (the ERROR lines above)\n";
      return kExitError;
    }
    return failed == 0 ? kExitOk : kExitDifferent;
  } catch (const std::exception& e) {
    err << "vtp compare-dir: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
