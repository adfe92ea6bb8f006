// GIF encoding through giflib (GifAnimation.h).
#include "GifAnimation.h"

#include <cstring>
#include <gif_lib.h>

namespace vbox::plot {

namespace {

int appendToString(GifFileType *gif, const GifByteType *data, int length) {
  static_cast<std::string *>(gif->UserData)->append(reinterpret_cast<const char *>(data), static_cast<size_t>(length));
  return length;
}

io::IoStatus gifError(const std::string &path, int code) {
  const char *why = GifErrorString(code);
  return io::IoStatus::failure(path, std::string("GIF encoding failed: ") + (why ? why : "unknown error"));
}

} // namespace

io::IoStatus encodeGif(const std::vector<draw::RasterImage> &frames, int delayCentiseconds, std::string &bytes,
                       const std::string &path) {
  bytes.clear();
  if (frames.empty())
    return io::IoStatus::failure(path, "no pictures to animate");
  const int w = frames[0].width, h = frames[0].height;
  int error = 0;
  GifFileType *gif = EGifOpen(&bytes, appendToString, &error);
  if (!gif)
    return gifError(path, error);
  EGifSetGifVersion(gif, true);
  auto fail = [&](int code) {
    int closeError = 0;
    EGifCloseFile(gif, &closeError);
    bytes.clear();
    return gifError(path, code);
  };
  if (EGifPutScreenDesc(gif, w, h, 8, 0, nullptr) == GIF_ERROR)
    return fail(gif->Error);
  // NETSCAPE2.0 application extension: loop forever (convert's -loop 0).
  const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
  const GifByteType loop[] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif, sizeof netscape, netscape) == GIF_ERROR ||
      EGifPutExtensionBlock(gif, sizeof loop, loop) == GIF_ERROR || EGifPutExtensionTrailer(gif) == GIF_ERROR)
    return fail(gif->Error);

  const size_t pixels = static_cast<size_t>(w) * h;
  std::vector<GifByteType> red(pixels), green(pixels), blue(pixels), indices(pixels);
  for (const draw::RasterImage &img : frames) {
    if (img.width != w || img.height != h)
      return fail(E_GIF_ERR_DATA_TOO_BIG);
    for (size_t i = 0; i < pixels; ++i) {
      red[i] = img.rgb[3 * i];
      green[i] = img.rgb[3 * i + 1];
      blue[i] = img.rgb[3 * i + 2];
    }
    int colours = 256;
    GifColorType palette[256];
    std::memset(palette, 0, sizeof palette);
    if (GifQuantizeBuffer(static_cast<unsigned>(w), static_cast<unsigned>(h), &colours, red.data(), green.data(),
                          blue.data(), indices.data(), palette) == GIF_ERROR)
      return fail(E_GIF_ERR_NOT_ENOUGH_MEM);
    ColorMapObject *map = GifMakeMapObject(256, palette);
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.DelayTime = delayCentiseconds;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    size_t n = EGifGCBToExtension(&gcb, ext);
    bool ok = EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) != GIF_ERROR &&
              EGifPutImageDesc(gif, 0, 0, w, h, false, map) != GIF_ERROR;
    for (int y = 0; ok && y < h; ++y)
      ok = EGifPutLine(gif, indices.data() + static_cast<size_t>(y) * w, w) != GIF_ERROR;
    GifFreeMapObject(map);
    if (!ok)
      return fail(gif->Error);
  }
  if (EGifCloseFile(gif, &error) == GIF_ERROR) {
    bytes.clear();
    return gifError(path, error);
  }
  return io::IoStatus::success();
}

} // namespace vbox::plot
