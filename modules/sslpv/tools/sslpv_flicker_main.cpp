// brume-sslpv-flicker: frame-to-frame change of the light SSLPV adds, from three frame sequences
// the sandbox wrote along one camera path (the same --dt and --frames): SSLPV on with the setting
// under test, SSLPV on with another setting, SSLPV off.
//
// Per frame t and sequence s, the added light is d_t = on_t - off_t (8-bit sRGB PNGs, the three
// channels, in units of 1/255). SSLPV's pixels in frames t and t+1 are those where either d differs
// from 0. The flicker of s is mean |d_{t+1} - d_t| over those pixels and channels, over all t,
// divided by the mean |d| over the same pixels: the camera's own motion changes d too, so the figure
// is compared between settings on the same path, not read as an absolute.
//
//   brume-sslpv-flicker <dir A> <dir B> <dir off> <frames>
#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
};

Image load(const std::string& dir, int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "/frame_%04d.png", frame);
  const std::string path = dir + name;
  Image im;
  int n = 0;
  unsigned char* p = stbi_load(path.c_str(), &im.w, &im.h, &n, 3);
  if (p == nullptr) {
    std::fprintf(stderr, "brume-sslpv-flicker: cannot read %s\n", path.c_str());
    std::exit(1);
  }
  im.rgb.assign(p, p + static_cast<std::size_t>(im.w) * static_cast<std::size_t>(im.h) * 3);
  stbi_image_free(p);
  return im;
}

struct Flicker {
  double change = 0.0, level = 0.0;
  long samples = 0;
};

Flicker measure(const std::string& on, const std::string& off, int frames) {
  Flicker f;
  Image a0 = load(on, 0), o0 = load(off, 0);
  for (int t = 1; t < frames; ++t) {
    Image a1 = load(on, t), o1 = load(off, t);
    if (a1.w != o1.w || a1.h != o1.h || a1.w != a0.w || a1.h != a0.h) {
      std::fprintf(stderr, "brume-sslpv-flicker: frame %d sizes differ\n", t);
      std::exit(1);
    }
    for (std::size_t p = 0; p < a1.rgb.size(); p += 3) {
      bool sslpv = false;
      for (std::size_t c = 0; c < 3; ++c)
        sslpv = sslpv || a0.rgb[p + c] != o0.rgb[p + c] || a1.rgb[p + c] != o1.rgb[p + c];
      if (!sslpv) continue;
      for (std::size_t c = 0; c < 3; ++c) {
        const int d0 = a0.rgb[p + c] - o0.rgb[p + c], d1 = a1.rgb[p + c] - o1.rgb[p + c];
        f.change += std::abs(d1 - d0);
        f.level += 0.5 * (std::abs(d0) + std::abs(d1));
        ++f.samples;
      }
    }
    a0 = std::move(a1);
    o0 = std::move(o1);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: brume-sslpv-flicker <dir A> <dir B> <dir off> <frames>\n");
    return 2;
  }
  const int frames = std::atoi(argv[4]);
  if (frames < 2) {
    std::fprintf(stderr, "brume-sslpv-flicker: frames = %s: need at least 2\n", argv[4]);
    return 2;
  }
  for (int s = 0; s < 2; ++s) {
    const Flicker f = measure(argv[1 + s], argv[3], frames);
    const double n = static_cast<double>(f.samples);
    std::printf("%s: mean |d(t+1) - d(t)| %.4f / 255, mean |d| %.4f / 255, ratio %.4f (%ld pixel-channels)\n",
                argv[1 + s], f.change / n, f.level / n, f.change / f.level, f.samples);
  }
  return 0;
}
