#include "image/png_file.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* libpng's error handler: keep the message, then unwind to the setjmp of the call. */
typedef struct failure {
    char *why;
    size_t size;
} failure;

static void on_error(png_structp png, png_const_charp message) {
    failure *f = (failure *)png_get_error_ptr(png);
    if (f && f->size) snprintf(f->why, f->size, "%s", message ? message : "libpng error");
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp message) {
    (void)png;
    (void)message;
}

static int fail(char *why, size_t size, const char *message) {
    if (size) snprintf(why, size, "%s", message);
    return 1;
}

int dlls_png_write(const char *path, int32_t width, int32_t height, int32_t channels, int32_t bits,
                   const void *pixels, size_t row_bytes, int srgb, double dots_per_inch, char *why,
                   size_t why_size) {
    static const int color_types[4] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                       PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || (bits != 8 && bits != 16))
        return fail(why, why_size, "unsupported PNG layout");
    FILE *file = fopen(path, "wb");
    if (!file) return fail(why, why_size, strerror(errno));
    failure f = {why, why_size};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &f, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        fclose(file);
        return fail(why, why_size, "out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(file);
        return 1;
    }
    png_init_io(png, file);
    /* zlib level 6 with the Up filter alone: renders are smooth down their columns, and
     * libpng's default of trying every filter per row costs far more time than it saves bytes
     * (docs/performance.md, "What a command line, a host and a drag pay"). */
    png_set_compression_level(png, 6);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, bits,
                 color_types[channels - 1], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    if (dots_per_inch > 0) {
        const png_uint_32 per_metre = (png_uint_32)(dots_per_inch / 0.0254 + 0.5);
        png_set_pHYs(png, info, per_metre, per_metre, PNG_RESOLUTION_METER);
    }
    png_write_info(png, info);
    if (bits == 16) {
        const unsigned probe = 1;
        if (*(const unsigned char *)&probe == 1) png_set_swap(png); /* PNG is big-endian */
    }
    for (int32_t y = 0; y < height; ++y)
        png_write_row(png, (png_const_bytep)pixels + (size_t)y * row_bytes);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    if (fclose(file) != 0) return fail(why, why_size, strerror(errno));
    return 0;
}

typedef struct memory_source {
    const uint8_t *bytes;
    size_t size, at;
} memory_source;

static void read_memory(png_structp png, png_bytep out, png_size_t n) {
    memory_source *m = (memory_source *)png_get_io_ptr(png);
    if (n > m->size - m->at) png_error(png, "the file ends early");
    memcpy(out, m->bytes + m->at, n);
    m->at += n;
}

/* Sets up a reader on the bytes with the transforms every caller wants; returns the number
 * of passes (1, or 7 for an interlaced file). Must run inside the caller's setjmp. */
static int start_read(png_structp png, png_infop info, dlls_png_info *out) {
    png_read_info(png, info);
    const int color = png_get_color_type(png, info);
    const int depth = png_get_bit_depth(png, info);
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth == 16) {
        const unsigned probe = 1;
        if (*(const unsigned char *)&probe == 1) png_set_swap(png);
    }
    const int passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    out->width = (int32_t)png_get_image_width(png, info);
    out->height = (int32_t)png_get_image_height(png, info);
    out->channels = png_get_channels(png, info);
    out->bits = png_get_bit_depth(png, info);
    return passes;
}

int dlls_png_read(const uint8_t *bytes, size_t size, dlls_png_begin_fn begin, dlls_png_row_fn row,
                  void *user, char *why, size_t why_size) {
    memory_source source = {bytes, size, 0};
    failure f = {why, why_size};
    /* Volatile: they change between setjmp and a longjmp back to it. */
    png_bytep volatile line = NULL;
    png_bytep volatile whole = NULL;
    uint16_t *volatile samples = NULL;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &f, on_error, on_warning);
    png_infop pinfo = png ? png_create_info_struct(png) : NULL;
    if (!pinfo) {
        png_destroy_read_struct(&png, NULL, NULL);
        return fail(why, why_size, "out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        free(line);
        free(whole);
        free(samples);
        png_destroy_read_struct(&png, &pinfo, NULL);
        return 1;
    }
    png_set_read_fn(png, &source, read_memory);
    dlls_png_info info;
    const int passes = start_read(png, pinfo, &info);
    if (begin(user, &info) != 0) png_error(png, "refused by the caller");
    const size_t count = (size_t)info.width * (size_t)info.channels;
    const size_t row_bytes = png_get_rowbytes(png, pinfo);
    samples = (uint16_t *)malloc(count * sizeof(uint16_t));
    /* An interlaced file needs every row at once; a plain one is read a row at a time. */
    if (passes > 1)
        whole = (png_bytep)malloc(row_bytes * (size_t)info.height);
    else
        line = (png_bytep)malloc(row_bytes);
    if (!samples || (!whole && !line)) png_error(png, "out of memory");
    if (whole)
        for (int pass = 0; pass < passes; ++pass)
            for (int32_t y = 0; y < info.height; ++y)
                png_read_row(png, whole + (size_t)y * row_bytes, NULL);
    for (int32_t y = 0; y < info.height; ++y) {
        png_bytep src = whole ? whole + (size_t)y * row_bytes : line;
        if (!whole) png_read_row(png, src, NULL);
        if (info.bits == 16)
            memcpy(samples, src, count * sizeof(uint16_t));
        else
            for (size_t k = 0; k < count; ++k) samples[k] = (uint16_t)(src[k] * 257u);
        row(user, y, samples);
    }
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &pinfo, NULL);
    free(line);
    free(whole);
    free(samples);
    return 0;
}
