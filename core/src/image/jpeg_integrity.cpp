#include "srs/image/jpeg_integrity.hpp"

#include <csetjmp>
#include <cstdio>  // jpeglib.h needs FILE and size_t first

#include <jpeglib.h>

namespace srs {

namespace {

/// libjpeg's error manager, extended with the place to jump back to and the first message.
struct StrictErrorManager {
    jpeg_error_mgr base;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
    int warnings;
};

extern "C" void stopOnError(j_common_ptr info) {
    auto* manager = reinterpret_cast<StrictErrorManager*>(info->err);
    (*info->err->format_message)(info, manager->message);
    std::longjmp(manager->jump, 1);
}

extern "C" void recordWarning(j_common_ptr info, int level) {
    if (level >= 0)
        return;  // trace messages, not problems
    auto* manager = reinterpret_cast<StrictErrorManager*>(info->err);
    if (manager->warnings++ == 0)
        (*info->err->format_message)(info, manager->message);
}

}  // namespace

JpegIntegrity checkJpegIntegrity(std::string_view bytes) {
    JpegIntegrity out;
    // Nothing with a destructor is changed between setjmp and a jump back to it:
    // the row buffer belongs to libjpeg's pool, freed by jpeg_destroy_decompress.
    jpeg_decompress_struct info{};
    StrictErrorManager manager{};
    info.err = jpeg_std_error(&manager.base);
    manager.base.error_exit = stopOnError;
    manager.base.emit_message = recordWarning;
    if (setjmp(manager.jump) != 0) {
        jpeg_destroy_decompress(&info);
        out.damaged = true;
        out.message = manager.message;
        out.warnings = manager.warnings;
        return out;
    }
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()),
                 static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&info, TRUE);
    info.scale_num = 1;
    info.scale_denom = 8;  // the entropy decoding is the same at any scale
    info.dct_method = JDCT_IFAST;
    info.do_fancy_upsampling = FALSE;
    jpeg_start_decompress(&info);
    JSAMPARRAY rows = (*info.mem->alloc_sarray)(
        reinterpret_cast<j_common_ptr>(&info), JPOOL_IMAGE,
        info.output_width * static_cast<JDIMENSION>(info.output_components), 1);
    while (info.output_scanline < info.output_height)
        jpeg_read_scanlines(&info, rows, 1);
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
    out.warnings = manager.warnings;
    out.damaged = manager.warnings > 0;
    if (out.damaged)
        out.message = manager.message;
    return out;
}

}  // namespace srs
