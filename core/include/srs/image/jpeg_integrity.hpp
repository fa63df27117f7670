#pragma once
// libjpeg's own verdict on a JPEG's data. cv::imread decodes a damaged JPEG as
// far as it can and only prints "Corrupt JPEG data" on stderr; this decodes the
// file once more with libjpeg (at 1/8 scale: every Huffman code is still read)
// and returns what libjpeg warned or failed with.
#include <string>
#include <string_view>

namespace srs {

struct JpegIntegrity {
    bool damaged = false;
    std::string message;  ///< libjpeg's first warning or its error, when damaged
    int warnings = 0;     ///< how many warnings libjpeg emitted
};

/// Checks the JPEG held in `bytes` (the whole file).
[[nodiscard]] JpegIntegrity checkJpegIntegrity(std::string_view bytes);

}  // namespace srs
