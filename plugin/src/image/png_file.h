/* png_file.h: PNG files through libpng (already loaded with Cairo), in C: libpng reports
 * errors by longjmp, which must not cross C++ frames. Every function returns 0 on success and
 * otherwise writes a message to `why` (at most why_size bytes, NUL-terminated). */
#ifndef DLLS_PNG_FILE_H
#define DLLS_PNG_FILE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes `height` rows of `width` pixels, `channels` (1-4) samples each, of `bits` (8 or 16,
 * native-endian uint16) per sample, `row_bytes` apart, to `path`. srgb: an sRGB chunk;
 * dots_per_inch > 0: a pHYs chunk. */
int dlls_png_write(const char *path, int32_t width, int32_t height, int32_t channels, int32_t bits,
                   const void *pixels, size_t row_bytes, int srgb, double dots_per_inch, char *why,
                   size_t why_size);

/* Reading from memory: `begin` sees the file's size and channels after expansion (palette to
 * RGB, tRNS to alpha, gray below 8 bits to 8) and returns 0 to go on; then `row` gets every
 * row, in order, as width * channels samples scaled to 0-65535. Neither may throw or longjmp. */
typedef struct dlls_png_info {
    int32_t width, height, channels, bits; /* bits: 8 or 16 as stored */
} dlls_png_info;

typedef int (*dlls_png_begin_fn)(void *user, const dlls_png_info *info);
typedef void (*dlls_png_row_fn)(void *user, int32_t y, const uint16_t *samples);
int dlls_png_read(const uint8_t *bytes, size_t size, dlls_png_begin_fn begin, dlls_png_row_fn row,
                  void *user, char *why, size_t why_size);

#ifdef __cplusplus
}
#endif

#endif
