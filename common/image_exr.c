/*
 * OpenEXR encoding and decoding of RGBA through OpenEXRCore 3.1 (the C
 * API), to and from memory. Writing follows the library's own test
 * sequence; reading decodes every channel planar, since 3.1's fast path
 * for exactly four HALF channels decoded interleaved to FLOAT swaps the
 * channels (fixed in 3.3).
 */
#include "image.h"

#include <OpenEXR/openexr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct membuf {
    unsigned char *p;
    size_t n, cap;
    const unsigned char *in;
    size_t in_len;
} membuf;

static int64_t mem_write(exr_const_context_t ctxt, void *user, const void *buffer, uint64_t sz, uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    membuf *m = (membuf *)user;
    (void)ctxt;
    (void)error_cb;
    if (offset + sz > m->cap) {
        size_t cap = m->cap ? m->cap : 65536;
        unsigned char *q;
        while (cap < offset + sz) cap *= 2;
        q = realloc(m->p, cap);
        if (!q) return -1;
        memset(q + m->cap, 0, cap - m->cap);
        m->p = q;
        m->cap = cap;
    }
    memcpy(m->p + offset, buffer, sz);
    if (offset + sz > m->n) m->n = offset + sz;
    return (int64_t)sz;
}

static int64_t mem_read(exr_const_context_t ctxt, void *user, void *buffer, uint64_t sz, uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    membuf *m = (membuf *)user;
    (void)ctxt;
    (void)error_cb;
    if (offset >= m->in_len) return 0;
    if (sz > m->in_len - offset) sz = m->in_len - offset;
    memcpy(buffer, m->in + offset, sz);
    return (int64_t)sz;
}

static int64_t mem_size(exr_const_context_t ctxt, void *user)
{
    (void)ctxt;
    return (int64_t)((membuf *)user)->in_len;
}

static void quiet(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    (void)ctxt;
    (void)code;
    (void)msg;
}

/* Offset of a channel in interleaved RGBA floats, by name. */
static int channel_offset(const char *name)
{
    switch (name[0]) {
    case 'R': return 0;
    case 'G': return 1;
    case 'B': return 2;
    default: return 3;
    }
}

#define EXR_TRY(call, what)                                                                          \
    do {                                                                                             \
        exr_result_t rv_ = (call);                                                                   \
        if (rv_ != EXR_ERR_SUCCESS) {                                                                \
            snprintf(err, err_cap, "exr: %s: %s", what, exr_get_default_error_message(rv_));        \
            goto fail;                                                                               \
        }                                                                                            \
    } while (0)

int image_encode_exr(const float *rgba, int width, int height, unsigned char **out, size_t *out_len, char *err, size_t err_cap)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx = NULL;
    exr_encode_pipeline_t enc;
    membuf m;
    int part, lines, y, have_enc = 0, c;
    memset(&m, 0, sizeof m);
    memset(&enc, 0, sizeof enc);
    *out = NULL;
    *out_len = 0;
    init.user_data = &m;
    init.write_fn = mem_write;
    init.error_handler_fn = quiet;
    EXR_TRY(exr_start_write(&ctx, "memory.exr", EXR_WRITE_FILE_DIRECTLY, &init), "start");
    EXR_TRY(exr_add_part(ctx, "rgba", EXR_STORAGE_SCANLINE, &part), "add part");
    EXR_TRY(exr_initialize_required_attr_simple(ctx, part, width, height, EXR_COMPRESSION_ZIP), "attributes");
    {
        static const char *names[4] = {"A", "B", "G", "R"};
        for (c = 0; c < 4; c++) EXR_TRY(exr_add_channel(ctx, part, names[c], EXR_PIXEL_HALF, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1), "channel");
    }
    EXR_TRY(exr_attr_set_string(ctx, part, "software", "libhair"), "software attribute");
    EXR_TRY(exr_write_header(ctx), "header");
    EXR_TRY(exr_get_scanlines_per_chunk(ctx, part, &lines), "chunk size");
    for (y = 0; y < height; y += lines) {
        exr_chunk_info_t ci;
        EXR_TRY(exr_write_scanline_chunk_info(ctx, part, y, &ci), "chunk info");
        if (!have_enc) {
            EXR_TRY(exr_encoding_initialize(ctx, part, &ci, &enc), "encoder");
            have_enc = 1;
        } else {
            EXR_TRY(exr_encoding_update(ctx, part, &ci, &enc), "encoder update");
        }
        for (c = 0; c < enc.channel_count; c++) {
            exr_coding_channel_info_t *ch = &enc.channels[c];
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = 4;
            ch->user_pixel_stride = 16;
            ch->user_line_stride = 16 * width;
            ch->encode_from_ptr = (const uint8_t *)(rgba + ((size_t)ci.start_y * width) * 4 + channel_offset(ch->channel_name));
        }
        if (y == 0) EXR_TRY(exr_encoding_choose_default_routines(ctx, part, &enc), "encoder routines");
        EXR_TRY(exr_encoding_run(ctx, part, &enc), "encode");
    }
    if (have_enc) exr_encoding_destroy(ctx, &enc);
    have_enc = 0;
    EXR_TRY(exr_finish(&ctx), "finish");
    *out = m.p;
    *out_len = m.n;
    return 0;
fail:
    if (have_enc) exr_encoding_destroy(ctx, &enc);
    if (ctx) exr_finish(&ctx);
    free(m.p);
    return -1;
}

int image_decode_exr(const unsigned char *bytes, size_t len, float **out, int *width, int *height, char *err, size_t err_cap)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx = NULL;
    exr_decode_pipeline_t dec;
    exr_attr_box2i_t dw;
    membuf m;
    float *planes = NULL, *px = NULL;
    int lines, y, w, h, have_dec = 0, c;
    size_t i;
    memset(&m, 0, sizeof m);
    memset(&dec, 0, sizeof dec);
    *out = NULL;
    m.in = bytes;
    m.in_len = len;
    init.user_data = &m;
    init.read_fn = mem_read;
    init.size_fn = mem_size;
    init.error_handler_fn = quiet;
    EXR_TRY(exr_start_read(&ctx, "memory.exr", &init), "open");
    EXR_TRY(exr_get_data_window(ctx, 0, &dw), "data window");
    w = dw.max.x - dw.min.x + 1;
    h = dw.max.y - dw.min.y + 1;
    if (w < 1 || h < 1 || (size_t)w * (size_t)h > ((size_t)1 << 28)) {
        snprintf(err, err_cap, "exr: bad data window %d x %d", w, h);
        goto fail;
    }
    planes = calloc((size_t)w * h * 4, sizeof(float));
    px = malloc((size_t)w * h * 4 * sizeof(float));
    if (!planes || !px) {
        snprintf(err, err_cap, "exr: out of memory");
        goto fail;
    }
    EXR_TRY(exr_get_scanlines_per_chunk(ctx, 0, &lines), "chunk size");
    for (y = dw.min.y; y <= dw.max.y; y += lines) {
        exr_chunk_info_t ci;
        EXR_TRY(exr_read_scanline_chunk_info(ctx, 0, y, &ci), "chunk info");
        if (!have_dec) {
            EXR_TRY(exr_decoding_initialize(ctx, 0, &ci, &dec), "decoder");
            have_dec = 1;
        } else {
            EXR_TRY(exr_decoding_update(ctx, 0, &ci, &dec), "decoder update");
        }
        for (c = 0; c < dec.channel_count; c++) {
            exr_coding_channel_info_t *ch = &dec.channels[c];
            int k = channel_offset(ch->channel_name);
            /* planar floats: the swapped interleaved path is never taken */
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = 4;
            ch->user_pixel_stride = 4;
            ch->user_line_stride = 4 * w;
            ch->decode_to_ptr = (uint8_t *)(planes + (size_t)k * w * h + (size_t)(ci.start_y - dw.min.y) * w);
        }
        if (y == dw.min.y) EXR_TRY(exr_decoding_choose_default_routines(ctx, 0, &dec), "decoder routines");
        EXR_TRY(exr_decoding_run(ctx, 0, &dec), "decode");
    }
    if (have_dec) exr_decoding_destroy(ctx, &dec);
    have_dec = 0;
    exr_finish(&ctx);
    for (i = 0; i < (size_t)w * h; i++)
        for (c = 0; c < 4; c++) px[4 * i + c] = planes[(size_t)c * w * h + i];
    free(planes);
    *out = px;
    *width = w;
    *height = h;
    return 0;
fail:
    if (have_dec) exr_decoding_destroy(ctx, &dec);
    if (ctx) exr_finish(&ctx);
    free(planes);
    free(px);
    return -1;
}
