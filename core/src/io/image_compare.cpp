#include "vtp/io/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace vtp {
namespace {

constexpr int kTile = 8;  // changed regions are clusters of touching 8 x 8 tiles

void checkOptions(const ImageCompareOptions& o) {
  if (o.tolerance < 0 || o.tolerance > 254)
    throw std::invalid_argument("the channel tolerance must be 0 to 254, not " +
                                std::to_string(o.tolerance));
  if (o.window < 4 || o.window > 4096)
    throw std::invalid_argument("the window must be 4 to 4096 pixels, not " +
                                std::to_string(o.window));
  if (!(o.bound >= 0.0 && o.bound <= 100.0))
    throw std::invalid_argument("the bound is a per cent of a window: 0 to 100");
}

// Largest channel difference of each pixel.
std::vector<std::uint8_t> deltas(const RgbImage& a, const RgbImage& b) {
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  std::vector<std::uint8_t> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    int m = 0;
    for (int c = 0; c < 3; ++c)
      m = std::max(m, std::abs(int(a.rgb[i * 3 + c]) - b.rgb[i * 3 + c]));
    d[i] = static_cast<std::uint8_t>(m);
  }
  return d;
}

std::vector<ChangedRegion> regionsOf(const std::vector<std::uint8_t>& delta, int w, int h,
                                     int tolerance) {
  const int tw = (w + kTile - 1) / kTile, th = (h + kTile - 1) / kTile;
  std::vector<char> changedTile(static_cast<std::size_t>(tw) * th, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (delta[static_cast<std::size_t>(y) * w + x] > tolerance)
        changedTile[static_cast<std::size_t>(y / kTile) * tw + x / kTile] = 1;

  std::vector<ChangedRegion> regions;
  std::vector<char> seen(changedTile.size(), 0);
  std::vector<int> stack;
  for (std::size_t start = 0; start < changedTile.size(); ++start) {
    if (!changedTile[start] || seen[start]) continue;
    ChangedRegion r{w, h, -1, -1, 0, 0};
    seen[start] = 1;
    stack.assign(1, static_cast<int>(start));
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      const int tx = t % tw, ty = t / tw;
      for (int y = ty * kTile; y < std::min(h, (ty + 1) * kTile); ++y)
        for (int x = tx * kTile; x < std::min(w, (tx + 1) * kTile); ++x) {
          const int d = delta[static_cast<std::size_t>(y) * w + x];
          if (d <= tolerance) continue;
          ++r.pixels;
          r.largestDelta = std::max(r.largestDelta, d);
          r.x0 = std::min(r.x0, x);
          r.y0 = std::min(r.y0, y);
          r.x1 = std::max(r.x1, x);
          r.y1 = std::max(r.y1, y);
        }
      for (int ny = std::max(0, ty - 1); ny <= std::min(th - 1, ty + 1); ++ny)
        for (int nx = std::max(0, tx - 1); nx <= std::min(tw - 1, tx + 1); ++nx) {
          const std::size_t k = static_cast<std::size_t>(ny) * tw + nx;
          if (changedTile[k] && !seen[k]) {
            seen[k] = 1;
            stack.push_back(static_cast<int>(k));
          }
        }
    }
    regions.push_back(r);
  }
  std::stable_sort(
      regions.begin(), regions.end(),
      [](const ChangedRegion& p, const ChangedRegion& q) { return p.pixels > q.pixels; });
  return regions;
}

}  // namespace

ImageComparison compareImages(const RgbImage& a, const RgbImage& b,
                              const ImageCompareOptions& options, const std::string& nameA,
                              const std::string& nameB) {
  checkOptions(options);
  if (a.width != b.width || a.height != b.height)
    throw InputError("image sizes differ: " + nameA + " is " + std::to_string(a.width) + "x" +
                     std::to_string(a.height) + ", " + nameB + " is " + std::to_string(b.width) +
                     "x" + std::to_string(b.height));
  const int w = a.width, h = a.height;
  ImageComparison r;
  if (w == 0 || h == 0) {
    r.passed = true;
    return r;
  }
  const std::vector<std::uint8_t> delta = deltas(a, b);

  // Summed-area table of the changed mask: every window's count in O(1).
  const std::size_t stride = static_cast<std::size_t>(w) + 1;
  std::vector<long> sat(stride * (static_cast<std::size_t>(h) + 1), 0);
  for (int y = 0; y < h; ++y) {
    long row = 0;
    for (int x = 0; x < w; ++x) {
      row += delta[static_cast<std::size_t>(y) * w + x] > options.tolerance ? 1 : 0;
      sat[(y + 1) * stride + x + 1] = sat[y * stride + x + 1] + row;
    }
  }
  r.changedPixels = sat[static_cast<std::size_t>(h) * stride + w];
  r.changedPpm = 1e6 * static_cast<double>(r.changedPixels) / (static_cast<double>(w) * h);

  const int ww = std::min(options.window, w), wh = std::min(options.window, h);
  long worst = 0;
  if (r.changedPixels > 0) {
    for (int y = 0; y + wh <= h; ++y)
      for (int x = 0; x + ww <= w; ++x) {
        const long count = sat[(y + wh) * stride + x + ww] - sat[y * stride + x + ww] -
                           sat[(y + wh) * stride + x] + sat[y * stride + x];
        if (count > worst) {
          worst = count;
          r.worstX = x;
          r.worstY = y;
        }
      }
    r.regions = regionsOf(delta, w, h, options.tolerance);
  }
  r.score = 100.0 * static_cast<double>(worst) / (static_cast<double>(ww) * wh);
  r.passed = r.score <= options.bound;
  return r;
}

RgbImage readScreenshotPng(const std::string& path, const char* role) {
  try {
    return readPng(path);
  } catch (const InputError& e) {
    throw InputError(std::string(role) + " " + e.what());
  }
}

ImageComparison compareImageFiles(const std::string& a, const std::string& b,
                                  const ImageCompareOptions& options, const std::string& diffOut) {
  const RgbImage ia = readScreenshotPng(a, "output");
  const RgbImage ib = readScreenshotPng(b, "baseline");
  const ImageComparison r = compareImages(ia, ib, options, a, b);
  if (!diffOut.empty()) writePng(diffOut, differenceImage(ia, ib, r, options));
  return r;
}

RgbImage differenceImage(const RgbImage& a, const RgbImage& b, const ImageComparison& result,
                         const ImageCompareOptions& options) {
  RgbImage out;
  out.width = b.width;
  out.height = b.height;
  out.rgb.resize(b.rgb.size());
  auto clamp8 = [](double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); };
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x) {
      const std::uint8_t* pa = a.pixel(x, y);
      const std::uint8_t* pb = b.pixel(x, y);
      std::uint8_t* po = out.pixel(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c)
        d = std::max(d, std::abs(int(pa[c]) - pb[c]));
      if (d > options.tolerance) {
        const double t = d / 255.0;  // orange, yellow, white
        po[0] = 255;
        po[1] = clamp8(64.0 + 380.0 * t);
        po[2] = clamp8((t - 0.5) * 510.0);
      } else {
        const std::uint8_t g = clamp8(0.35 * (0.299 * pb[0] + 0.587 * pb[1] + 0.114 * pb[2]));
        po[0] = po[1] = po[2] = g;
      }
    }
  auto plot = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= out.width || y >= out.height) return;
    std::uint8_t* p = out.pixel(x, y);
    p[0] = 255;
    p[1] = 0;
    p[2] = 255;
  };
  for (const ChangedRegion& r : result.regions) {
    const int x0 = r.x0 - 3, y0 = r.y0 - 3, x1 = r.x1 + 3, y1 = r.y1 + 3;
    for (int x = x0; x <= x1; ++x) {
      plot(x, y0);
      plot(x, y1);
    }
    for (int y = y0; y <= y1; ++y) {
      plot(x0, y);
      plot(x1, y);
    }
  }
  return out;
}

std::string describeRegions(const ImageComparison& result, std::size_t limit) {
  std::ostringstream s;
  const std::size_t n = std::min(limit, result.regions.size());
  for (std::size_t i = 0; i < n; ++i) {
    const ChangedRegion& r = result.regions[i];
    s << "  x " << r.x0 << "-" << r.x1 << ", y " << r.y0 << "-" << r.y1 << ": " << r.pixels
      << (r.pixels == 1 ? " pixel" : " pixels") << ", channel delta up to " << r.largestDelta
      << '\n';
  }
  if (result.regions.size() > n) s << "  and " << result.regions.size() - n << " more regions\n";
  return s.str();
}

}  // namespace vtp
