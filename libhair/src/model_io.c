/*
 * Model files: the whole model (scalp, hair tree with every GC parameter of
 * eq. 4 and every scalp contour of §4.2, strand settings, seed and random
 * state, the slot pool with its handle generations and free list, the
 * clusters' colours, names and frizz) to and
 * from a byte buffer, in the little-endian, versioned, chunked format of
 * docs/model-format.md. No paper section: the paper's models are its
 * authors' files; ours must survive every save, crash and bad file.
 *
 * Loading validates the whole buffer before it touches the model (a failed
 * load leaves the model as it was), naming the field and byte offset of
 * the first fault. Then the tree is rebuilt slot for slot, so the loaded
 * model hashes (hair_model_hash) exactly as the saved one and later edits
 * allocate the same slots and handles as they would have in the saved
 * context. The saver validates its own output with the same parser.
 */
#include "bytes.h"
#include "context.h"
#include "curl.h"
#include "frizz.h"
#include "gc.h"
#include "journal.h"
#include "roots.h"
#include "scalp.h"
#include "strand.h"
#include "tree.h"
#include "vec.h"

#define TAG(a, b, c, d) ((uint32_t)(a) | ((uint32_t)(b) << 8) | ((uint32_t)(c) << 16) | ((uint32_t)(d) << 24))
#define TAG_INFO TAG('I', 'N', 'F', 'O')
#define TAG_RAND TAG('R', 'A', 'N', 'D')
#define TAG_SCLP TAG('S', 'C', 'L', 'P')
#define TAG_STRD TAG('S', 'T', 'R', 'D')
#define TAG_NODE TAG('N', 'O', 'D', 'E')
#define TAG_SLOT TAG('S', 'L', 'O', 'T')
#define TAG_END TAG('E', 'N', 'D', ' ')
#define TAG_NAME TAG('n', 'a', 'm', 'e') /* ancillary: older readers skip it */
#define TAG_CURL TAG('C', 'U', 'R', 'L') /* required when present: older readers refuse it */
#define MF_CURL_ENTRY 20u /* slot, turns, phase, ramp, radius */
#define TAG_ROOT TAG('R', 'O', 'O', 'T') /* explicit strand roots (roots.c): only when the model has them */
#define TAG_FRIZ TAG('F', 'R', 'I', 'Z') /* required when present: older readers refuse it */
#define MF_FRIZ_ENTRY 20u /* slot, amplitude, frequency, ramp, seed */

enum { CH_INFO, CH_RAND, CH_SCLP, CH_STRD, CH_NODE, CH_SLOT, CH_COUNT };
static const uint32_t chunk_tags[CH_COUNT] = {TAG_INFO, TAG_RAND, TAG_SCLP, TAG_STRD, TAG_NODE, TAG_SLOT};
static const char *const chunk_names[CH_COUNT] = {"INFO", "RAND", "SCLP", "STRD", "NODE", "SLOT"};

#define MF_HEADER 24u   /* magic[8], version, header_bytes, flags, reserved */
#define MF_CHUNK 12u    /* tag, size, crc32 of the payload */
#define MF_INFO 16u     /* control_points, reserved, model_hash */
#define MF_RAND 24u     /* seed, state, inc */
#define MF_STRD 16u     /* count, segments, tip_variation, sampling */
#define MF_SLOT 16u     /* gen_span, free_count, tail_start, reserved */
#define MF_NODE_FIXED 16u /* slot, parent, temp_binder, flags */
#define MF_NODE_COLOR 1u  /* flags: the cluster has its own colour */
#define MF_CONTOUR_FLOATS (3u + HAIR__CS)
#define MF_MAX_SLOT 65534u /* handles keep slot + 1 in 16 bits */
/* Bound of every coordinate, radius, scale and colour (cm or a factor):
 * the model's own (base.h), which the calls that set them keep. Twist:
 * radians. */
#define MF_MAX_VALUE HAIR__MAX_VALUE
#define MF_MAX_TWIST 1e7f

/* Fuzzing builds (the libFuzzer convention's macro, set by `make fuzz`)
 * accept any checksum so that the fuzzer reaches the fields behind it. */
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
#define HAIR__SKIP_CRC 1
#else
#define HAIR__SKIP_CRC 0
#endif

static const unsigned char model_magic[8] = {0x89, 'H', 'M', 'D', '\r', '\n', 0x1A, '\n'};

static uint32_t gc_floats(uint32_t K)
{
    return K * (3u + 1u + HAIR__CS + 3u) + 3u;
}

static uint32_t node_record_bytes(uint32_t K)
{
    return MF_NODE_FIXED + 4u * (MF_CONTOUR_FLOATS + gc_floats(K) + 3u);
}

/* ---- CRC-32 (IEEE 802.3, reflected, as zlib and PNG) ----------------------- */

static const uint32_t crc_table[256] = {
    0x00000000u, 0x77073096u, 0xEE0E612Cu, 0x990951BAu, 0x076DC419u, 0x706AF48Fu, 0xE963A535u, 0x9E6495A3u,
    0x0EDB8832u, 0x79DCB8A4u, 0xE0D5E91Eu, 0x97D2D988u, 0x09B64C2Bu, 0x7EB17CBDu, 0xE7B82D07u, 0x90BF1D91u,
    0x1DB71064u, 0x6AB020F2u, 0xF3B97148u, 0x84BE41DEu, 0x1ADAD47Du, 0x6DDDE4EBu, 0xF4D4B551u, 0x83D385C7u,
    0x136C9856u, 0x646BA8C0u, 0xFD62F97Au, 0x8A65C9ECu, 0x14015C4Fu, 0x63066CD9u, 0xFA0F3D63u, 0x8D080DF5u,
    0x3B6E20C8u, 0x4C69105Eu, 0xD56041E4u, 0xA2677172u, 0x3C03E4D1u, 0x4B04D447u, 0xD20D85FDu, 0xA50AB56Bu,
    0x35B5A8FAu, 0x42B2986Cu, 0xDBBBC9D6u, 0xACBCF940u, 0x32D86CE3u, 0x45DF5C75u, 0xDCD60DCFu, 0xABD13D59u,
    0x26D930ACu, 0x51DE003Au, 0xC8D75180u, 0xBFD06116u, 0x21B4F4B5u, 0x56B3C423u, 0xCFBA9599u, 0xB8BDA50Fu,
    0x2802B89Eu, 0x5F058808u, 0xC60CD9B2u, 0xB10BE924u, 0x2F6F7C87u, 0x58684C11u, 0xC1611DABu, 0xB6662D3Du,
    0x76DC4190u, 0x01DB7106u, 0x98D220BCu, 0xEFD5102Au, 0x71B18589u, 0x06B6B51Fu, 0x9FBFE4A5u, 0xE8B8D433u,
    0x7807C9A2u, 0x0F00F934u, 0x9609A88Eu, 0xE10E9818u, 0x7F6A0DBBu, 0x086D3D2Du, 0x91646C97u, 0xE6635C01u,
    0x6B6B51F4u, 0x1C6C6162u, 0x856530D8u, 0xF262004Eu, 0x6C0695EDu, 0x1B01A57Bu, 0x8208F4C1u, 0xF50FC457u,
    0x65B0D9C6u, 0x12B7E950u, 0x8BBEB8EAu, 0xFCB9887Cu, 0x62DD1DDFu, 0x15DA2D49u, 0x8CD37CF3u, 0xFBD44C65u,
    0x4DB26158u, 0x3AB551CEu, 0xA3BC0074u, 0xD4BB30E2u, 0x4ADFA541u, 0x3DD895D7u, 0xA4D1C46Du, 0xD3D6F4FBu,
    0x4369E96Au, 0x346ED9FCu, 0xAD678846u, 0xDA60B8D0u, 0x44042D73u, 0x33031DE5u, 0xAA0A4C5Fu, 0xDD0D7CC9u,
    0x5005713Cu, 0x270241AAu, 0xBE0B1010u, 0xC90C2086u, 0x5768B525u, 0x206F85B3u, 0xB966D409u, 0xCE61E49Fu,
    0x5EDEF90Eu, 0x29D9C998u, 0xB0D09822u, 0xC7D7A8B4u, 0x59B33D17u, 0x2EB40D81u, 0xB7BD5C3Bu, 0xC0BA6CADu,
    0xEDB88320u, 0x9ABFB3B6u, 0x03B6E20Cu, 0x74B1D29Au, 0xEAD54739u, 0x9DD277AFu, 0x04DB2615u, 0x73DC1683u,
    0xE3630B12u, 0x94643B84u, 0x0D6D6A3Eu, 0x7A6A5AA8u, 0xE40ECF0Bu, 0x9309FF9Du, 0x0A00AE27u, 0x7D079EB1u,
    0xF00F9344u, 0x8708A3D2u, 0x1E01F268u, 0x6906C2FEu, 0xF762575Du, 0x806567CBu, 0x196C3671u, 0x6E6B06E7u,
    0xFED41B76u, 0x89D32BE0u, 0x10DA7A5Au, 0x67DD4ACCu, 0xF9B9DF6Fu, 0x8EBEEFF9u, 0x17B7BE43u, 0x60B08ED5u,
    0xD6D6A3E8u, 0xA1D1937Eu, 0x38D8C2C4u, 0x4FDFF252u, 0xD1BB67F1u, 0xA6BC5767u, 0x3FB506DDu, 0x48B2364Bu,
    0xD80D2BDAu, 0xAF0A1B4Cu, 0x36034AF6u, 0x41047A60u, 0xDF60EFC3u, 0xA867DF55u, 0x316E8EEFu, 0x4669BE79u,
    0xCB61B38Cu, 0xBC66831Au, 0x256FD2A0u, 0x5268E236u, 0xCC0C7795u, 0xBB0B4703u, 0x220216B9u, 0x5505262Fu,
    0xC5BA3BBEu, 0xB2BD0B28u, 0x2BB45A92u, 0x5CB36A04u, 0xC2D7FFA7u, 0xB5D0CF31u, 0x2CD99E8Bu, 0x5BDEAE1Du,
    0x9B64C2B0u, 0xEC63F226u, 0x756AA39Cu, 0x026D930Au, 0x9C0906A9u, 0xEB0E363Fu, 0x72076785u, 0x05005713u,
    0x95BF4A82u, 0xE2B87A14u, 0x7BB12BAEu, 0x0CB61B38u, 0x92D28E9Bu, 0xE5D5BE0Du, 0x7CDCEFB7u, 0x0BDBDF21u,
    0x86D3D2D4u, 0xF1D4E242u, 0x68DDB3F8u, 0x1FDA836Eu, 0x81BE16CDu, 0xF6B9265Bu, 0x6FB077E1u, 0x18B74777u,
    0x88085AE6u, 0xFF0F6A70u, 0x66063BCAu, 0x11010B5Cu, 0x8F659EFFu, 0xF862AE69u, 0x616BFFD3u, 0x166CCF45u,
    0xA00AE278u, 0xD70DD2EEu, 0x4E048354u, 0x3903B3C2u, 0xA7672661u, 0xD06016F7u, 0x4969474Du, 0x3E6E77DBu,
    0xAED16A4Au, 0xD9D65ADCu, 0x40DF0B66u, 0x37D83BF0u, 0xA9BCAE53u, 0xDEBB9EC5u, 0x47B2CF7Fu, 0x30B5FFE9u,
    0xBDBDF21Cu, 0xCABAC28Au, 0x53B39330u, 0x24B4A3A6u, 0xBAD03605u, 0xCDD70693u, 0x54DE5729u, 0x23D967BFu,
    0xB3667A2Eu, 0xC4614AB8u, 0x5D681B02u, 0x2A6F2B94u, 0xB40BBE37u, 0xC30C8EA1u, 0x5A05DF1Bu, 0x2D02EF8Du,
};

static uint32_t crc32_of(const unsigned char *p, size_t n)
{
    uint32_t crc = 0xFFFFFFFFu;
    while (n--) crc = (crc >> 8) ^ crc_table[(crc ^ *p++) & 0xFFu];
    return ~crc;
}

/* ---- the parser: validates a whole file into a summary ---------------------- */

typedef struct mf_parse {
    const unsigned char *p;
    size_t len;
    char *msg;
    size_t msg_cap;
    size_t at[CH_COUNT];   /* payload offsets */
    size_t size[CH_COUNT]; /* payload sizes */
    uint32_t version;
    uint32_t K;
    uint32_t nodes, roots, leaves, max_depth, max_slot;
    uint32_t record_bytes;
    uint32_t gen_span, free_count, tail_start;
    uint64_t model_hash, seed;
    hair_strand_desc strands;
    size_t name_at, name_size; /* the 'name' chunk's payload, size 0 when absent */
    size_t curl_at, curl_size; /* the 'CURL' chunk's payload, 0 when absent */
    size_t root_at, root_size; /* the ROOT chunk's payload, root_at 0 when absent */
    size_t frizz_at, frizz_size; /* the 'FRIZ' chunk's payload, 0 when absent */
    uint32_t bits[2048]; /* 65536 slots: seen in NODE or in the free list */
    uint32_t node_bits[2048]; /* slots of NODE records not yet named */
} mf_parse;

static float f32_at(const mf_parse *m, size_t off)
{
    return hair__get_f32(m->p + off);
}

/* Floats n at off finite and within +-limit; *bad receives the index of
 * the first that is not. */
static int finite_run(const mf_parse *m, size_t off, uint32_t n, float limit, uint32_t *bad)
{
    uint32_t i;
    for (i = 0; i < n; i++) {
        float v = f32_at(m, off + 4u * i);
        if (!hair__finite(v) || v > limit || v < -limit) {
            *bad = i;
            return 0;
        }
    }
    return 1;
}

static int bit_test_set(uint32_t *bits, uint32_t i)
{
    uint32_t w = i >> 5, b = 1u << (i & 31u);
    int was = (bits[w] & b) != 0;
    bits[w] |= b;
    return was;
}

static int is_upper(unsigned char c)
{
    return c >= 'A' && c <= 'Z';
}

/* A chunk tag as text, non-printable bytes as '?'. */
static void tag_text(const unsigned char *p, char out[5])
{
    int i;
    for (i = 0; i < 4; i++) out[i] = p[i] >= 32 && p[i] < 127 ? (char)p[i] : '?';
    out[4] = '\0';
}

/* Walks the chunk list: signature, version, every chunk's bounds and CRC,
 * the END chunk's CRC of everything before it. */
static hair_result mf_chunks(mf_parse *m)
{
    size_t at, hdr;
    uint32_t flags, i;
    if (m->len < MF_HEADER)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: %u bytes, shorter than the %u-byte header (truncated)", (unsigned)m->len, MF_HEADER);
    if (memcmp(m->p, model_magic, 8) != 0) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset 0: not a libhair model file (signature)");
    m->version = hair__get_u32(m->p + 8);
    if (m->version < 1 || m->version > HAIR_MODEL_FORMAT_VERSION)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset 8: version = %u, this libhair reads versions 1..%u", m->version,
                       (unsigned)HAIR_MODEL_FORMAT_VERSION);
    hdr = hair__get_u32(m->p + 12);
    if (hdr < MF_HEADER || hdr > m->len || (hdr & 3u))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset 12: header_bytes = %u must be a multiple of 4 in %u..%u", (unsigned)hdr,
                       MF_HEADER, (unsigned)m->len);
    flags = hair__get_u32(m->p + 16);
    if (flags != 0) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset 16: flags = 0x%x, none are defined", flags);
    for (i = 0; i < CH_COUNT; i++) m->at[i] = 0;
    at = hdr;
    for (;;) {
        uint32_t tag, size, crc;
        size_t pad;
        char name[5];
        int k;
        if (m->len - at < MF_CHUNK)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: truncated (no END chunk)", (unsigned)at);
        tag = hair__get_u32(m->p + at);
        size = hair__get_u32(m->p + at + 4);
        crc = hair__get_u32(m->p + at + 8);
        if (size > m->len - at - MF_CHUNK)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: chunk size = %u runs past the end of the %u bytes (truncated)",
                           (unsigned)(at + 4), size, (unsigned)m->len);
        tag_text(m->p + at, name);
        if (!HAIR__SKIP_CRC && crc32_of(m->p + at + MF_CHUNK, size) != crc)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: chunk '%s' fails its CRC-32 (corrupted)", (unsigned)at, name);
        pad = (4u - (size & 3u)) & 3u;
        if (pad > m->len - at - MF_CHUNK - size)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: truncated in the padding of a chunk", (unsigned)(at + MF_CHUNK + size));
        if (tag == TAG_END) {
            size_t end = at + MF_CHUNK + size;
            if (size != 4) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: END chunk size = %u must be 4", (unsigned)(at + 4), size);
            if (!HAIR__SKIP_CRC && crc32_of(m->p, at) != hair__get_u32(m->p + at + MF_CHUNK))
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: the file's CRC-32 does not match (corrupted headers)", (unsigned)(at + MF_CHUNK));
            if (end != m->len)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: %u bytes after the END chunk", (unsigned)end, (unsigned)(m->len - end));
            break;
        }
        for (k = 0; k < CH_COUNT && chunk_tags[k] != tag; k++) {}
        if (tag == TAG_NAME) {
            if (m->name_at) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: a second name chunk", (unsigned)at);
            m->name_at = at + MF_CHUNK;
            m->name_size = size;
        } else if (tag == TAG_CURL) {
            if (m->curl_at) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: a second CURL chunk", (unsigned)at);
            m->curl_at = at + MF_CHUNK;
            m->curl_size = size;
        } else if (tag == TAG_ROOT) {
            if (m->root_at) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: a second ROOT chunk", (unsigned)at);
            m->root_at = at + MF_CHUNK;
            m->root_size = size;
        } else if (tag == TAG_FRIZ) {
            if (m->frizz_at) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: a second FRIZ chunk", (unsigned)at);
            m->frizz_at = at + MF_CHUNK;
            m->frizz_size = size;
        } else if (k < CH_COUNT) {
            if (m->at[k]) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: a second %s chunk", (unsigned)at, chunk_names[k]);
            m->at[k] = at + MF_CHUNK;
            m->size[k] = size;
        } else if (is_upper(m->p[at])) {
            /* an unknown critical chunk: a newer format's data this reader
             * cannot ignore (ancillary chunks start with a lower-case letter) */
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: unknown required chunk '%s'", (unsigned)at, name);
        }
        {
            size_t i2;
            for (i2 = 0; i2 < pad; i2++)
                if (m->p[at + MF_CHUNK + size + i2])
                    return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: padding byte is not zero", (unsigned)(at + MF_CHUNK + size + i2));
        }
        at += MF_CHUNK + size + pad;
    }
    for (i = 0; i < CH_COUNT; i++)
        if (!m->at[i]) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: the %s chunk is missing", chunk_names[i]);
    return HAIR_OK;
}

static hair_result need_size(mf_parse *m, int ch, size_t need)
{
    if (m->size[ch] < need)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: %s chunk of %u bytes, at least %u expected", (unsigned)(m->at[ch] - 8),
                       chunk_names[ch], (unsigned)m->size[ch], (unsigned)need);
    return HAIR_OK;
}

static hair_result mf_scalars(mf_parse *m)
{
    size_t o;
    uint32_t cols, rows, bad;
    float tv;
    hair_result r;
    if ((r = need_size(m, CH_INFO, MF_INFO)) != HAIR_OK) return r;
    o = m->at[CH_INFO];
    m->K = hair__get_u32(m->p + o);
    if (m->K < HAIR_MIN_CONTROL_POINTS || m->K > HAIR_MAX_CONTROL_POINTS)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: INFO.control_points = %u must be in 4..16", (unsigned)o, m->K);
    m->model_hash = hair__get_u64(m->p + o + 8);

    if ((r = need_size(m, CH_RAND, MF_RAND)) != HAIR_OK) return r;
    o = m->at[CH_RAND];
    m->seed = hair__get_u64(m->p + o);
    if (!(hair__get_u64(m->p + o + 16) & 1u))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: RAND.inc must be odd", (unsigned)(o + 16));

    if ((r = need_size(m, CH_STRD, MF_STRD)) != HAIR_OK) return r;
    o = m->at[CH_STRD];
    hair_strand_desc_init(&m->strands);
    m->strands.count = hair__get_u32(m->p + o);
    m->strands.segments = hair__get_u32(m->p + o + 4);
    m->strands.tip_variation = tv = f32_at(m, o + 8);
    m->strands.sampling = (int32_t)hair__get_u32(m->p + o + 12);
    if (m->strands.count > (1u << 22))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: STRD.count = %u must be <= 4194304", (unsigned)o, m->strands.count);
    if (m->strands.segments < 1 || m->strands.segments > HAIR_MAX_SEGMENTS)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: STRD.segments = %u must be in 1..256", (unsigned)(o + 4), m->strands.segments);
    if (!hair__finite(tv) || tv < 0 || tv > 1)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: STRD.tip_variation = %g must be in [0, 1]", (unsigned)(o + 8), (double)tv);
    if (m->strands.sampling != HAIR_SAMPLING_UV && m->strands.sampling != HAIR_SAMPLING_AREA)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: STRD.sampling = %d is not a HAIR_SAMPLING_* value", (unsigned)(o + 12),
                       (int)m->strands.sampling);

    if ((r = need_size(m, CH_SCLP, 8)) != HAIR_OK) return r;
    o = m->at[CH_SCLP];
    cols = hair__get_u32(m->p + o);
    rows = hair__get_u32(m->p + o + 4);
    if (cols < 3 || cols > HAIR_MAX_SCALP_GRID || rows < 3 || rows > HAIR_MAX_SCALP_GRID)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: SCLP grid %u x %u must be 3..32 each", (unsigned)o, cols, rows);
    if ((r = need_size(m, CH_SCLP, 8u + 12u * cols * rows)) != HAIR_OK) return r;
    if (!finite_run(m, o + 8, 3u * cols * rows, MF_MAX_VALUE, &bad))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: SCLP point %u coordinate %u is not finite or beyond 1e6", (unsigned)(o + 8 + 4u * bad),
                       bad / 3, bad % 3);
    return HAIR_OK;
}

/* One node record: contour and GC values. */
static hair_result mf_node_values(mf_parse *m, uint32_t i, size_t o)
{
    const uint32_t K = m->K;
    size_t c = o + MF_NODE_FIXED, g = c + 4u * MF_CONTOUR_FLOATS;
    size_t pts = g, rad = pts + 12u * K, off = rad + 4u * K, sn = off + 4u * HAIR__CS * K, sb = sn + 4u * K, tw = sb + 4u * K,
           n0 = tw + 4u * K, col = n0 + 12u;
    uint32_t k, j, bad, flags;
    float radius, n[3];
    if (!finite_run(m, c, MF_CONTOUR_FLOATS, MF_MAX_VALUE, &bad))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u contour value %u is not finite or beyond 1e6", (unsigned)(c + 4u * bad), i, bad);
    radius = f32_at(m, c + 8);
    if (!(radius > 0))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u contour.radius = %g must be > 0", (unsigned)(c + 8), i, (double)radius);
    for (j = 0; j < HAIR__CS; j++) {
        float o2 = f32_at(m, c + 12 + 4u * j);
        if (!(radius + o2 > 0))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u contour.radius + offsets[%u] = %g must be > 0",
                           (unsigned)(c + 12 + 4u * j), i, j, (double)(radius + o2));
    }
    /* points up to scale_b, then normal0; twist may wind further */
    if (!finite_run(m, g, gc_floats(K) - 3u - K, MF_MAX_VALUE, &bad))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc value %u is not finite or beyond 1e6", (unsigned)(g + 4u * bad), i, bad);
    if (!finite_run(m, n0, 3u, MF_MAX_VALUE, &bad))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc.normal0[%u] is not finite or beyond 1e6", (unsigned)(n0 + 4u * bad), i, bad);
    if (!finite_run(m, tw, K, MF_MAX_TWIST, &bad))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc.twist[%u] is not finite or beyond 1e7", (unsigned)(tw + 4u * bad), i, bad);
    for (k = 0; k < K; k++) {
        float rk = f32_at(m, rad + 4u * k), s;
        if (!(rk > 0))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc.radius[%u] = %g must be > 0", (unsigned)(rad + 4u * k), i, k,
                           (double)rk);
        for (j = 0; j < HAIR__CS; j++) {
            float o2 = f32_at(m, off + 4u * (HAIR__CS * k + j));
            if (!(rk + o2 > 0))
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc.radius[%u] + offsets[%u][%u] = %g must be > 0",
                               (unsigned)(off + 4u * (HAIR__CS * k + j)), i, k, k, j, (double)(rk + o2));
        }
        s = f32_at(m, sn + 4u * k);
        if (!(s > 0))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc.scale_n[%u] = %g must be > 0", (unsigned)(sn + 4u * k), i, k, (double)s);
        s = f32_at(m, sb + 4u * k);
        if (!(s > 0))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc.scale_b[%u] = %g must be > 0", (unsigned)(sb + 4u * k), i, k, (double)s);
    }
    for (j = 0; j < 3; j++) n[j] = f32_at(m, n0 + 4u * j);
    if (!(hair__dot3(n, n) > 0))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u gc.normal0 is zero", (unsigned)n0, i);
    flags = hair__get_u32(m->p + o + 12);
    if (flags & ~MF_NODE_COLOR)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u flags = 0x%x, only 0x1 (colour) is defined", (unsigned)(o + 12), i, flags);
    for (j = 0; j < 3; j++) {
        float v = f32_at(m, col + 4u * j);
        if (!hair__finite(v) || v < 0 || v > MF_MAX_VALUE || (!(flags & MF_NODE_COLOR) && v != 0))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u color[%u] = %g must be finite and >= 0 (0 without the colour flag)",
                           (unsigned)(col + 4u * j), i, j, (double)v);
    }
    return HAIR_OK;
}

static hair_result mf_nodes(mf_parse *m)
{
    const uint32_t need_rec = node_record_bytes(m->K);
    uint32_t path[HAIR_MAX_DEPTH], depth = 0, i;
    size_t o;
    hair_result r;
    if ((r = need_size(m, CH_NODE, 8)) != HAIR_OK) return r;
    o = m->at[CH_NODE];
    m->nodes = hair__get_u32(m->p + o);
    m->record_bytes = hair__get_u32(m->p + o + 4);
    if (m->nodes > MF_MAX_SLOT + 1u)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: NODE.count = %u must be <= 65535", (unsigned)o, m->nodes);
    if (m->record_bytes < need_rec || m->record_bytes > (1u << 20) || (m->record_bytes & 3u))
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: NODE.record_bytes = %u must be a multiple of 4, >= %u for %u control points",
                       (unsigned)(o + 4), m->record_bytes, need_rec, m->K);
    if ((uint64_t)(m->size[CH_NODE] - 8) < (uint64_t)m->nodes * m->record_bytes)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: NODE.count = %u: the chunk of %u bytes is too small for %u records of %u bytes",
                       (unsigned)o, m->nodes, (unsigned)m->size[CH_NODE], m->nodes, m->record_bytes);
    m->roots = m->leaves = m->max_depth = m->max_slot = 0;
    for (i = 0; i < m->nodes; i++) {
        size_t ro = o + 8 + (size_t)i * m->record_bytes;
        uint32_t slot = hair__get_u32(m->p + ro), parent = hair__get_u32(m->p + ro + 4), binder = hair__get_u32(m->p + ro + 8);
        if (slot > MF_MAX_SLOT)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u slot = %u must be <= 65534", (unsigned)ro, i, slot);
        if (bit_test_set(m->bits, slot))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u slot = %u is used twice", (unsigned)ro, i, slot);
        if (slot > m->max_slot) m->max_slot = slot;
        bit_test_set(m->node_bits, slot);
        /* pre-order: the parent is on the path from the root to the node
         * before; siblings follow each other in order */
        if (parent == HAIR__NONE) {
            depth = 0;
            m->roots++;
        } else {
            while (depth && path[depth - 1] != parent) depth--;
            if (!depth)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u parent = %u is not an earlier node on its branch (tree out of order)",
                               (unsigned)(ro + 4), i, parent);
            if (depth >= HAIR_MAX_DEPTH)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u is at depth %u, deeper than %u", (unsigned)(ro + 4), i, depth,
                               (unsigned)HAIR_MAX_DEPTH - 1);
        }
        if (depth > m->max_depth) m->max_depth = depth;
        path[depth++] = slot;
        if (binder != 0 && (binder & 0xFFFFu) == 0)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u temp_binder = 0x%x is not a handle", (unsigned)(ro + 8), i, binder);
        if ((r = mf_node_values(m, i, ro)) != HAIR_OK) return r;
        /* a node is a leaf unless the next one is its child */
        if (i + 1 == m->nodes || hair__get_u32(m->p + ro + m->record_bytes + 4) != slot) m->leaves++;
    }
    return HAIR_OK;
}

static hair_result mf_slots(mf_parse *m)
{
    size_t o;
    uint32_t i;
    hair_result r;
    if ((r = need_size(m, CH_SLOT, MF_SLOT)) != HAIR_OK) return r;
    o = m->at[CH_SLOT];
    m->gen_span = hair__get_u32(m->p + o);
    m->free_count = hair__get_u32(m->p + o + 4);
    m->tail_start = hair__get_u32(m->p + o + 8);
    if (m->gen_span > MF_MAX_SLOT + 1u)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: SLOT.gen_span = %u must be <= 65535", (unsigned)o, m->gen_span);
    if (m->tail_start > MF_MAX_SLOT + 1u)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: SLOT.tail_start = %u must be <= 65535", (unsigned)(o + 8), m->tail_start);
    if (m->free_count > m->tail_start)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: SLOT.free_count = %u exceeds tail_start = %u", (unsigned)(o + 4),
                       m->free_count, m->tail_start);
    if ((r = need_size(m, CH_SLOT, MF_SLOT + 2u * ((size_t)m->gen_span + m->free_count))) != HAIR_OK) return r;
    if (m->nodes && m->max_slot >= m->tail_start)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: SLOT.tail_start = %u but slot %u is in use", (unsigned)(o + 8), m->tail_start,
                       m->max_slot);
    for (i = 0; i < m->free_count; i++) {
        size_t fo = o + MF_SLOT + 2u * ((size_t)m->gen_span + i);
        uint32_t s = hair__get_u16(m->p + fo);
        if (s >= m->tail_start)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: free slot %u = %u must be below tail_start = %u", (unsigned)fo, i, s,
                           m->tail_start);
        if (bit_test_set(m->bits, s))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: free slot %u = %u is in use or listed twice", (unsigned)fo, i, s);
    }
    /* every slot below the never-used tail is either a node or free */
    if (m->nodes + m->free_count != m->tail_start)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: %u nodes and %u free slots do not cover the %u slots below tail_start",
                       (unsigned)(o + 8), m->nodes, m->free_count, m->tail_start);
    return HAIR_OK;
}

/* Every temporary binder is a cluster of the file (slot and generation),
 * not the node itself. Whether bindings form a cycle needs the slots
 * indexed, which only the load has room for (binders_acyclic). */
static hair_result mf_binders(mf_parse *m)
{
    size_t o = m->at[CH_NODE] + 8;
    uint32_t i;
    for (i = 0; i < m->nodes; i++, o += m->record_bytes) {
        uint32_t slot = hair__get_u32(m->p + o), binder = hair__get_u32(m->p + o + 8), bs = (binder & 0xFFFFu) - 1u, gen;
        if (!binder) continue;
        gen = bs < m->gen_span ? hair__get_u16(m->p + m->at[CH_SLOT] + MF_SLOT + 2u * bs) : 0u;
        if (bs > MF_MAX_SLOT || !(m->node_bits[bs >> 5] & (1u << (bs & 31u))) || (binder >> 16) != gen)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u temp_binder = 0x%x is not a cluster of this file",
                              (unsigned)(o + 8), i, binder);
        if (bs == slot)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: node %u temp_binder = 0x%x is the node itself", (unsigned)(o + 8), i,
                              binder);
    }
    return HAIR_OK;
}

/* The ancillary 'name' chunk: count, then per entry a node's slot, the
 * name's length and its bytes padded to 4. */
static hair_result mf_names(mf_parse *m)
{
    size_t o = m->name_at, end = m->name_at + m->name_size;
    uint32_t count, i, j;
    if (!m->name_at) return HAIR_OK;
    if (m->name_size < 4) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: name chunk of %u bytes, at least 4 expected", (unsigned)o,
                                         (unsigned)m->name_size);
    count = hair__get_u32(m->p + o);
    o += 4;
    for (i = 0; i < count; i++) {
        uint32_t slot, len;
        if (end - o < 8) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: name.count = %u but entry %u is truncated", (unsigned)o, count, i);
        slot = hair__get_u32(m->p + o);
        len = hair__get_u32(m->p + o + 4);
        if (slot > MF_MAX_SLOT || !(m->node_bits[slot >> 5] & (1u << (slot & 31u))))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: name %u slot = %u is not a cluster or is named twice", (unsigned)o, i, slot);
        m->node_bits[slot >> 5] &= ~(1u << (slot & 31u));
        if (len < 1 || len > HAIR_MAX_NAME)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: name %u length = %u must be 1..%u", (unsigned)(o + 4), i, len,
                           (unsigned)HAIR_MAX_NAME);
        o += 8;
        if (end - o < ((len + 3u) & ~3u))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: name %u runs past the end of its chunk", (unsigned)o, i);
        for (j = 0; j < len; j++)
            if (!hair__name_byte_ok(m->p[o + j]))
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: name %u byte %u = 0x%x is a control character", (unsigned)(o + j), i, j,
                               (unsigned)m->p[o + j]);
        for (; j < ((len + 3u) & ~3u); j++)
            if (m->p[o + j]) return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: name %u padding byte is not zero", (unsigned)(o + j), i);
        o += (len + 3u) & ~3u;
    }
    if (o != end)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: %u bytes after the last of name.count = %u entries", (unsigned)o,
                       (unsigned)(end - o), count);
    return HAIR_OK;
}

/* The 'CURL' chunk: count, then per entry a node's slot and its curl
 * (turns, phase, ramp, radius), in the nodes' pre-order. Walks the nodes
 * alongside, so that every leaf's branch can be checked against the
 * strands' segments (curl.c: 4 segments a turn). */
static hair_result mf_curls(mf_parse *m)
{
    size_t o = m->curl_at, end = m->curl_at + m->curl_size, ro;
    uint32_t count, i, next = 0, depth = 0, path[HAIR_MAX_DEPTH];
    float rate[HAIR_MAX_DEPTH];
    if (!m->curl_at) return HAIR_OK;
    if (m->curl_size < 4)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: CURL chunk of %u bytes, at least 4 expected", (unsigned)o,
                          (unsigned)m->curl_size);
    count = hair__get_u32(m->p + o);
    if ((uint64_t)count * MF_CURL_ENTRY != m->curl_size - 4)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: CURL.count = %u needs %u bytes of entries, the chunk has %u", (unsigned)o,
                          count, (unsigned)((uint64_t)count * MF_CURL_ENTRY), (unsigned)(m->curl_size - 4));
    o += 4;
    ro = m->at[CH_NODE] + 8;
    for (i = 0; i < m->nodes; i++, ro += m->record_bytes) {
        const uint32_t slot = hair__get_u32(m->p + ro), parent = hair__get_u32(m->p + ro + 4);
        float own = 0, below;
        if (parent == HAIR__NONE) depth = 0;
        else
            while (depth && path[depth - 1] != parent) depth--;
        below = depth ? rate[depth - 1] : 0.0f;
        if (next < count && hair__get_u32(m->p + o) == slot) {
            const float turns = f32_at(m, o + 4), phase = f32_at(m, o + 8), ramp = f32_at(m, o + 12), radius = f32_at(m, o + 16);
            if (!hair__finite(turns) || turns > 100 || turns < -100)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: curl %u turns = %g must be finite, |turns| <= 100", (unsigned)(o + 4),
                                  next, (double)turns);
            if (!hair__finite(phase) || phase > 1e3f || phase < -1e3f)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: curl %u phase = %g must be finite, |phase| <= 1e3", (unsigned)(o + 8),
                                  next, (double)phase);
            if (!hair__finite(ramp) || ramp < 0 || !(ramp < 1))
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: curl %u ramp = %g must be in [0, 1)", (unsigned)(o + 12), next,
                                  (double)ramp);
            if (!hair__finite(radius) || radius < 0 || radius > 1e3f)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: curl %u radius = %g must be in [0, 1e3] cm", (unsigned)(o + 16), next,
                                  (double)radius);
            if (turns == 0 && radius == 0)
                return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: curl %u of slot %u winds nothing (turns and radius 0)", (unsigned)o, next,
                                  slot);
            own = (turns < 0 ? -turns : turns) / (1.0f - ramp);
            next++;
            o += MF_CURL_ENTRY;
        }
        rate[depth] = below + own;
        path[depth++] = slot;
        /* a leaf: its branch's turns must fit the strands' segments */
        if ((i + 1 == m->nodes || hair__get_u32(m->p + ro + m->record_bytes + 4) != slot) &&
            rate[depth - 1] * HAIR__CURL_SEGMENTS_PER_TURN > (float)m->strands.segments)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT,
                              "model file: offset %u: the curls on the branch of node %u (slot %u) wind %g turns per unit of length, more than STRD.segments = "
                              "%u hold at %d a turn",
                              (unsigned)m->curl_at, i, slot, (double)rate[depth - 1], m->strands.segments, HAIR__CURL_SEGMENTS_PER_TURN);
    }
    if (next < count)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: curl %u slot = %u is not a cluster, named twice or out of the nodes' pre-order",
                          (unsigned)o, next, hair__get_u32(m->p + o));
    (void)end;
    return HAIR_OK;
}

/* The 'FRIZ' chunk: count, then per entry a node's slot and its own frizz
 * (amplitude, frequency, ramp, seed), in the nodes' pre-order. */
static hair_result mf_frizz(mf_parse *m)
{
    size_t o = m->frizz_at, ro;
    uint32_t count, i, next = 0;
    if (!m->frizz_at) return HAIR_OK;
    if (m->frizz_size < 4)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: FRIZ chunk of %u bytes, at least 4 expected", (unsigned)o,
                          (unsigned)m->frizz_size);
    count = hair__get_u32(m->p + o);
    if ((uint64_t)count * MF_FRIZ_ENTRY != m->frizz_size - 4)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: FRIZ.count = %u needs %u bytes of entries, the chunk has %u", (unsigned)o,
                          count, (unsigned)((uint64_t)count * MF_FRIZ_ENTRY), (unsigned)(m->frizz_size - 4));
    o += 4;
    ro = m->at[CH_NODE] + 8;
    for (i = 0; i < m->nodes && next < count; i++, ro += m->record_bytes) {
        const float amplitude = f32_at(m, o + 4), frequency = f32_at(m, o + 8), ramp = f32_at(m, o + 12);
        if (hair__get_u32(m->p + ro) != hair__get_u32(m->p + o)) continue;
        if (!hair__finite(amplitude) || amplitude < 0 || amplitude > HAIR__FRIZZ_MAX_AMPLITUDE)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: frizz %u amplitude = %g must be in [0, 100] cm", (unsigned)(o + 4), next,
                              (double)amplitude);
        if (!hair__finite(frequency) || !(frequency > 0) || frequency > HAIR__FRIZZ_MAX_FREQUENCY)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: frizz %u frequency = %g must be in (0, 64]", (unsigned)(o + 8), next,
                              (double)frequency);
        if (!hair__finite(ramp) || ramp < 0 || !(ramp < 1))
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: frizz %u ramp = %g must be in [0, 1)", (unsigned)(o + 12), next,
                              (double)ramp);
        next++;
        o += MF_FRIZ_ENTRY;
    }
    if (next < count)
        return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: frizz %u slot = %u is not a cluster, listed twice or out of the nodes' pre-order",
                          (unsigned)o, next, hair__get_u32(m->p + o));
    return HAIR_OK;
}

static hair_result mf_parse_all(mf_parse *m, const void *buf, size_t len, char *msg, size_t msg_cap)
{
    hair_result r;
    memset(m, 0, sizeof *m);
    m->p = (const unsigned char *)buf;
    m->len = len;
    m->msg = msg;
    m->msg_cap = msg_cap;
    if (!buf) return hair__fail(m->msg, m->msg_cap, HAIR_E_ARGUMENT, "model file: buffer is NULL");
    if ((r = mf_chunks(m)) != HAIR_OK) return r;
    if ((r = mf_scalars(m)) != HAIR_OK) return r;
    if ((r = mf_nodes(m)) != HAIR_OK) return r;
    if ((r = mf_slots(m)) != HAIR_OK) return r;
    if ((r = mf_binders(m)) != HAIR_OK) return r;
    if ((r = mf_names(m)) != HAIR_OK) return r;
    if ((r = mf_curls(m)) != HAIR_OK) return r;
    if (m->root_at) {
        char why[160];
        size_t off;
        if (hair__roots_check(m->p + m->root_at, m->root_size, m->strands.count, &off, why, sizeof why) != HAIR_OK)
            return hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, "model file: offset %u: %s", (unsigned)(m->root_at + off), why);
    }
    return mf_frizz(m);
}

/* ---- probe and load ---------------------------------------------------------- */

static void fill_info(const mf_parse *m, hair_model_file_info *out)
{
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    out->version = m->version;
    out->control_points = m->K;
    out->clusters = m->nodes;
    out->roots = m->roots;
    out->leaves = m->leaves;
    out->max_depth = m->max_depth;
    out->min_max_clusters = m->nodes ? m->max_slot + 1u : 1u;
    out->strands = m->strands.count;
    out->segments = m->strands.segments;
    out->seed = m->seed;
    out->model_hash = m->model_hash;
}

void hair_model_file_info_init(hair_model_file_info *info)
{
    if (!info) return;
    memset(info, 0, sizeof *info);
    info->struct_size = (uint32_t)sizeof *info;
}

hair_result hair_model_probe(const void *buf, size_t len, hair_model_file_info *out, char *message, size_t message_cap)
{
    mf_parse m;
    hair_result r;
    if (message && message_cap) message[0] = '\0';
    r = mf_parse_all(&m, buf, len, message, message_cap);
    if (r == HAIR_OK && out) fill_info(&m, out);
    return r;
}

/* Rebuilds the model from a validated file. */
static void apply(hair_ctx *ctx, const mf_parse *m)
{
    const uint32_t K = ctx->K, C = ctx->desc.max_clusters;
    const unsigned char *p = m->p;
    size_t o;
    uint32_t i, k, j, prev, last[HAIR_MAX_DEPTH];
    uint32_t *listed = ctx->slot_map; /* scratch: 1 for slots in use or already in the free list */

    /* the slot pool: generations, everything free and unlinked */
    o = m->at[CH_SLOT];
    for (i = 0; i < C; i++) {
        hair__node *nd = &ctx->nodes[i];
        memset(nd, 0, sizeof *nd);
        nd->generation = i < m->gen_span ? hair__get_u16(p + o + MF_SLOT + 2u * i) : 0u;
        nd->parent = nd->first_child = nd->next_sibling = nd->prev_sibling = HAIR__NONE;
        listed[i] = 0;
    }
    ctx->first_root = HAIR__NONE;
    ctx->live = 0;
    for (i = 0; i < HAIR_MAX_DEPTH; i++) last[i] = HAIR__NONE;

    /* nodes in pre-order: appending each to its parent keeps sibling order */
    o = m->at[CH_NODE] + 8;
    for (i = 0; i < m->nodes; i++, o += m->record_bytes) {
        uint32_t s = hair__get_u32(p + o), parent = hair__get_u32(p + o + 4);
        size_t c = o + MF_NODE_FIXED, g = c + 4u * MF_CONTOUR_FLOATS;
        hair__node *nd = &ctx->nodes[s];
        hair__scalp_contour *sc = &ctx->scalp_contours[s];
        hair_gc *gc = &ctx->gcs[s];
        nd->flags = HAIR__NODE_ALIVE | HAIR__NODE_DIRTY;
        nd->temp_binder = hair__get_u32(p + o + 8);
        nd->has_color = (hair__get_u32(p + o + 12) & MF_NODE_COLOR) ? 1u : 0u;
        /* the last node linked at this depth is the previous sibling when
         * it has the same parent: in pre-order a parent's children are the
         * only nodes of their depth between it and its next sibling */
        nd->parent = parent;
        nd->depth = parent == HAIR__NONE ? 0u : ctx->nodes[parent].depth + 1u;
        prev = last[nd->depth];
        if (prev != HAIR__NONE && ctx->nodes[prev].parent == parent) {
            ctx->nodes[prev].next_sibling = s;
            nd->prev_sibling = prev;
        } else if (parent == HAIR__NONE) {
            ctx->first_root = s;
        } else {
            ctx->nodes[parent].first_child = s;
        }
        if (parent != HAIR__NONE) ctx->nodes[parent].children++;
        last[nd->depth] = s;
        ctx->live++;
        listed[s] = 1;

        memset(sc, 0, sizeof *sc);
        sc->center[0] = hair__get_f32(p + c);
        sc->center[1] = hair__get_f32(p + c + 4);
        sc->radius = hair__get_f32(p + c + 8);
        for (j = 0; j < HAIR__CS; j++) sc->offsets[j] = hair__get_f32(p + c + 12 + 4u * j);
        hair__scalp_contour_box(sc);

        memset(gc, 0, sizeof *gc);
        gc->struct_size = (uint32_t)sizeof *gc;
        gc->control_points = K;
        for (k = 0; k < K; k++)
            for (j = 0; j < 3; j++) gc->points[k][j] = hair__get_f32(p + g + 4u * (3u * k + j));
        g += 12u * K;
        for (k = 0; k < K; k++) gc->radius[k] = hair__get_f32(p + g + 4u * k);
        g += 4u * K;
        for (k = 0; k < K; k++)
            for (j = 0; j < HAIR__CS; j++) gc->offsets[k][j] = hair__get_f32(p + g + 4u * (HAIR__CS * k + j));
        g += 4u * HAIR__CS * K;
        for (k = 0; k < K; k++) gc->scale_n[k] = hair__get_f32(p + g + 4u * k);
        g += 4u * K;
        for (k = 0; k < K; k++) gc->scale_b[k] = hair__get_f32(p + g + 4u * k);
        g += 4u * K;
        for (k = 0; k < K; k++) gc->twist[k] = hair__get_f32(p + g + 4u * k);
        g += 4u * K;
        for (j = 0; j < 3; j++) gc->normal0[j] = hair__get_f32(p + g + 4u * j);
        g += 12u;
        for (j = 0; j < 3; j++) nd->color[j] = hair__get_f32(p + g + 4u * j);
        hair__gc_frames(ctx, s);
    }

    /* the free list: the saved order, then the never-used tail ascending;
     * slots beyond this context's capacity do not exist here */
    o = m->at[CH_SLOT] + MF_SLOT + 2u * (size_t)m->gen_span;
    ctx->free_head = HAIR__NONE;
    prev = HAIR__NONE;
    for (i = 0; i < m->free_count + C; i++) {
        uint32_t s = i < m->free_count ? hair__get_u16(p + o + 2u * i) : m->tail_start + (i - m->free_count);
        if (i >= m->free_count && s >= C) break;
        if (s >= C || listed[s]) continue;
        listed[s] = 1;
        if (prev == HAIR__NONE) ctx->free_head = s;
        else ctx->nodes[prev].next_sibling = s;
        prev = s;
    }

    /* names (the slot pool was cleared above, so unnamed clusters have none) */
    if (m->name_at) {
        uint32_t count = hair__get_u32(p + m->name_at);
        o = m->name_at + 4;
        for (i = 0; i < count; i++) {
            uint32_t s = hair__get_u32(p + o), len = hair__get_u32(p + o + 4);
            memcpy(ctx->nodes[s].name, p + o + 8, len);
            o += 8 + ((len + 3u) & ~3u);
        }
    }

    /* curls, in the nodes' pre-order */
    if (m->curl_at) {
        uint32_t count = hair__get_u32(p + m->curl_at);
        o = m->curl_at + 4;
        for (i = 0; i < count; i++, o += MF_CURL_ENTRY) {
            hair__curl *cu = &ctx->nodes[hair__get_u32(p + o)].curl;
            cu->turns = hair__get_f32(p + o + 4);
            cu->phase = hair__get_f32(p + o + 8);
            cu->ramp = hair__get_f32(p + o + 12);
            cu->radius = hair__get_f32(p + o + 16);
        }
    }

    /* frizz, in the nodes' pre-order */
    if (m->frizz_at) {
        uint32_t count = hair__get_u32(p + m->frizz_at);
        o = m->frizz_at + 4;
        for (i = 0; i < count; i++, o += MF_FRIZ_ENTRY) {
            hair__frizz *fz = &ctx->nodes[hair__get_u32(p + o)].frizz;
            fz->amplitude = hair__get_f32(p + o + 4);
            fz->frequency = hair__get_f32(p + o + 8);
            fz->ramp = hair__get_f32(p + o + 12);
            fz->seed = hair__get_u32(p + o + 16);
        }
    }

    /* scalp, strand settings, seed and random state */
    o = m->at[CH_SCLP];
    ctx->scalp_cols = hair__get_u32(p + o);
    ctx->scalp_rows = hair__get_u32(p + o + 4);
    memset(ctx->scalp_points, 0, sizeof ctx->scalp_points);
    for (i = 0; i < 3u * ctx->scalp_cols * ctx->scalp_rows; i++) ctx->scalp_points[i] = hair__get_f32(p + o + 8 + 4u * i);
    ctx->strands = m->strands;
    ctx->root_count = 0;
    if (m->root_at) hair__roots_read(ctx, p + m->root_at);
    o = m->at[CH_RAND];
    ctx->seed = hair__get_u64(p + o);
    ctx->rng.state = hair__get_u64(p + o + 8);
    ctx->rng.inc = hair__get_u64(p + o + 16);
    hair__strands_resample_weights(ctx);

    /* everything derived is recomputed by the next update; the history of
     * the former model means nothing for this one */
    ctx->sampled = 0;
    ctx->owned = 0;
    ctx->roots_dirty = 1;
    ctx->owners_dirty = 1;
    ctx->owners_full = 1;
    hair__journal_reset(ctx);
    ctx->journal_lost = 0;
}

/* No cluster of the file follows itself through temporary bindings (each
 * follows its binder, else its parent: hair.h). The context's scratch
 * pools index the file's slots (all below max_clusters, checked): slot_map
 * holds each one's leader, visit the walk that reached it first. The
 * model is not touched. */
static hair_result binders_acyclic(hair_ctx *ctx, const mf_parse *m)
{
    const uint32_t C = ctx->desc.max_clusters;
    uint32_t *leader = ctx->slot_map, *seen = ctx->visit, i, s;
    size_t o = m->at[CH_NODE] + 8;
    hair_result r = HAIR_OK;
    for (s = 0; s < C; s++) {
        leader[s] = HAIR__NONE;
        seen[s] = 0;
    }
    for (i = 0; i < m->nodes; i++, o += m->record_bytes) {
        uint32_t binder = hair__get_u32(m->p + o + 8);
        leader[hair__get_u32(m->p + o)] = binder ? (binder & 0xFFFFu) - 1u : hair__get_u32(m->p + o + 4);
    }
    o = m->at[CH_NODE] + 8;
    for (i = 0; i < m->nodes && r == HAIR_OK; i++, o += m->record_bytes) {
        /* out-degree one: the walk from a node ends at a root, at a node an
         * earlier walk reached, or on its own path (a cycle) */
        for (s = hair__get_u32(m->p + o); s < C && !seen[s]; s = leader[s]) seen[s] = i + 1;
        if (s < C && seen[s] == i + 1)
            r = hair__fail(HAIR__MSG(ctx), HAIR_E_FORMAT, "hair_model_load: node %u (slot %u) follows itself through temporary bindings", i,
                           hair__get_u32(m->p + o));
    }
    /* the walks' marks start again from a clean pool */
    memset(seen, 0, sizeof(uint32_t) * C);
    ctx->visit_stamp = 0;
    return r;
}

hair_result hair_model_load(hair_ctx *ctx, const void *buf, size_t len)
{
    mf_parse m;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_model_load")) != HAIR_OK) return r;
    r = mf_parse_all(&m, buf, len, ctx->message, sizeof ctx->message);
    if (r) return r;
    if (m.K != ctx->K)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_model_load: the file's clusters have %u control points, the context's %u (create it with control_points = %u)",
                          m.K, ctx->K, m.K);
    if (m.nodes && m.max_slot >= ctx->desc.max_clusters)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_model_load: the file uses cluster slot %u, max_clusters = %u (needs >= %u)", m.max_slot,
                          ctx->desc.max_clusters, m.max_slot + 1u);
    if (m.strands.count > ctx->desc.max_strands)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_model_load: the file has %u strands, max_strands = %u", m.strands.count, ctx->desc.max_strands);
    if (m.root_at && hair__get_u32(m.p + m.root_at) > ctx->desc.max_strands)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_model_load: the file has %u explicit strand roots, max_strands = %u", hair__get_u32(m.p + m.root_at),
                          ctx->desc.max_strands);
    if (m.strands.segments > ctx->desc.max_segments)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_model_load: the file has %u segments per strand, max_segments = %u", m.strands.segments,
                          ctx->desc.max_segments);
    if ((r = binders_acyclic(ctx, &m)) != HAIR_OK) return r;
    apply(ctx, &m);
    ctx->message[0] = '\0';
    return HAIR_OK;
}

/* ---- the writer ------------------------------------------------------------------ */

/* Opens a chunk: returns the offset of its header. */
static size_t chunk_begin(hair__wr *w, uint32_t tag)
{
    size_t at = w->at;
    hair__wr_u32(w, tag);
    hair__wr_u32(w, 0);
    hair__wr_u32(w, 0);
    return at;
}

static void chunk_end(hair__wr *w, size_t at)
{
    size_t size = w->at - at - MF_CHUNK;
    hair__wr_patch_u32(w, at + 4, (uint32_t)size);
    if (hair__wr_fits(w)) hair__wr_patch_u32(w, at + 8, crc32_of(w->buf + at + MF_CHUNK, size));
    hair__wr_zeros(w, (4u - (size & 3u)) & 3u);
}

/* The slot after s in pre-order over the whole forest, HAIR__NONE at the end. */
static uint32_t preorder_next(const hair_ctx *ctx, uint32_t s)
{
    if (ctx->nodes[s].first_child != HAIR__NONE) return ctx->nodes[s].first_child;
    while (s != HAIR__NONE && ctx->nodes[s].next_sibling == HAIR__NONE) s = ctx->nodes[s].parent;
    return s == HAIR__NONE ? HAIR__NONE : ctx->nodes[s].next_sibling;
}

static uint32_t name_length(const hair__node *nd)
{
    uint32_t n = 0;
    while (n < HAIR_MAX_NAME && nd->name[n]) n++;
    return n;
}

/* The ancillary 'name' chunk, only when some cluster has a name: files of
 * unnamed models stay byte for byte what they were. */
static void write_names(const hair_ctx *ctx, hair__wr *w)
{
    uint32_t s, n = 0, count = 0, len;
    size_t at;
    for (s = ctx->first_root; s != HAIR__NONE && n < ctx->desc.max_clusters; s = preorder_next(ctx, s), n++)
        if (ctx->nodes[s].name[0]) count++;
    if (!count) return;
    at = chunk_begin(w, TAG_NAME);
    hair__wr_u32(w, count);
    for (s = ctx->first_root, n = 0; s != HAIR__NONE && n < ctx->desc.max_clusters; s = preorder_next(ctx, s), n++) {
        if (!(len = name_length(&ctx->nodes[s]))) continue;
        hair__wr_u32(w, s);
        hair__wr_u32(w, len);
        hair__wr_bytes(w, ctx->nodes[s].name, len);
        hair__wr_zeros(w, (4u - (len & 3u)) & 3u);
    }
    chunk_end(w, at);
}

/* The 'CURL' chunk, only when some cluster is curled (curl.c): files of
 * models without curls stay byte for byte what they were. */
static void write_curls(const hair_ctx *ctx, hair__wr *w)
{
    uint32_t s, n = 0, count = 0;
    size_t at;
    for (s = ctx->first_root; s != HAIR__NONE && n < ctx->desc.max_clusters; s = preorder_next(ctx, s), n++)
        if (hair__curl_active(&ctx->nodes[s].curl)) count++;
    if (!count) return;
    at = chunk_begin(w, TAG_CURL);
    hair__wr_u32(w, count);
    for (s = ctx->first_root, n = 0; s != HAIR__NONE && n < ctx->desc.max_clusters; s = preorder_next(ctx, s), n++) {
        const hair__curl *cu = &ctx->nodes[s].curl;
        if (!hair__curl_active(cu)) continue;
        hair__wr_u32(w, s);
        hair__wr_f32(w, cu->turns);
        hair__wr_f32(w, cu->phase);
        hair__wr_f32(w, cu->ramp);
        hair__wr_f32(w, cu->radius);
    }
    chunk_end(w, at);
}

/* The 'FRIZ' chunk, only when some cluster has a frizz of its own
 * (frizz.c): files of models without frizz stay byte for byte what they
 * were. */
static void write_frizz(const hair_ctx *ctx, hair__wr *w)
{
    uint32_t s, n = 0, count = 0;
    size_t at;
    for (s = ctx->first_root; s != HAIR__NONE && n < ctx->desc.max_clusters; s = preorder_next(ctx, s), n++)
        if (hair__frizz_own(&ctx->nodes[s].frizz)) count++;
    if (!count) return;
    at = chunk_begin(w, TAG_FRIZ);
    hair__wr_u32(w, count);
    for (s = ctx->first_root, n = 0; s != HAIR__NONE && n < ctx->desc.max_clusters; s = preorder_next(ctx, s), n++) {
        const hair__frizz *fz = &ctx->nodes[s].frizz;
        if (!hair__frizz_own(fz)) continue;
        hair__wr_u32(w, s);
        hair__wr_f32(w, fz->amplitude);
        hair__wr_f32(w, fz->frequency);
        hair__wr_f32(w, fz->ramp);
        hair__wr_u32(w, fz->seed);
    }
    chunk_end(w, at);
}

static void write_model(const hair_ctx *ctx, hair__wr *w)
{
    const uint32_t K = ctx->K, C = ctx->desc.max_clusters;
    uint32_t i, s, n, gen_span = 0, free_len = 0, tail, t;
    size_t at, count_at;

    hair__wr_bytes(w, model_magic, 8);
    hair__wr_u32(w, HAIR_MODEL_FORMAT_VERSION);
    hair__wr_u32(w, MF_HEADER);
    hair__wr_u32(w, 0);
    hair__wr_u32(w, 0);

    at = chunk_begin(w, TAG_INFO);
    hair__wr_u32(w, K);
    hair__wr_u32(w, 0);
    hair__wr_u64(w, hair_model_hash(ctx));
    chunk_end(w, at);

    at = chunk_begin(w, TAG_RAND);
    hair__wr_u64(w, ctx->seed);
    hair__wr_u64(w, ctx->rng.state);
    hair__wr_u64(w, ctx->rng.inc);
    chunk_end(w, at);

    at = chunk_begin(w, TAG_SCLP);
    hair__wr_u32(w, ctx->scalp_cols);
    hair__wr_u32(w, ctx->scalp_rows);
    hair__wr_f32s(w, ctx->scalp_points, 3u * ctx->scalp_cols * ctx->scalp_rows);
    chunk_end(w, at);

    at = chunk_begin(w, TAG_STRD);
    hair__wr_u32(w, ctx->strands.count);
    hair__wr_u32(w, ctx->strands.segments);
    hair__wr_f32(w, ctx->strands.tip_variation);
    hair__wr_u32(w, (uint32_t)ctx->strands.sampling);
    chunk_end(w, at);

    at = chunk_begin(w, TAG_NODE);
    count_at = w->at;
    hair__wr_u32(w, 0);
    hair__wr_u32(w, node_record_bytes(K));
    n = 0;
    for (s = ctx->first_root; s != HAIR__NONE && n < C; s = preorder_next(ctx, s), n++) {
        const hair__node *nd = &ctx->nodes[s];
        const hair__scalp_contour *sc = &ctx->scalp_contours[s];
        const hair_gc *g = &ctx->gcs[s];
        uint32_t k;
        hair__wr_u32(w, s);
        hair__wr_u32(w, nd->parent);
        hair__wr_u32(w, nd->temp_binder);
        hair__wr_u32(w, nd->has_color ? MF_NODE_COLOR : 0u);
        hair__wr_f32s(w, sc->center, 2);
        hair__wr_f32(w, sc->radius);
        hair__wr_f32s(w, sc->offsets, HAIR__CS);
        for (k = 0; k < K; k++) hair__wr_f32s(w, g->points[k], 3);
        hair__wr_f32s(w, g->radius, K);
        for (k = 0; k < K; k++) hair__wr_f32s(w, g->offsets[k], HAIR__CS);
        hair__wr_f32s(w, g->scale_n, K);
        hair__wr_f32s(w, g->scale_b, K);
        hair__wr_f32s(w, g->twist, K);
        hair__wr_f32s(w, g->normal0, 3);
        for (k = 0; k < 3; k++) hair__wr_f32(w, nd->has_color ? nd->color[k] : 0.0f);
    }
    hair__wr_patch_u32(w, count_at, n);
    chunk_end(w, at);

    /* the slot pool: generations up to the last nonzero one; the free list
     * up to its never-used tail (consecutive slots ending at the last) */
    for (i = 0; i < C; i++)
        if (ctx->nodes[i].generation) gen_span = i + 1;
    /* the free list's length and where its final run of consecutive
     * ascending slots ending at C-1 (never used since the pool was reset)
     * begins: that run is written as its first slot alone */
    {
        uint32_t expect = HAIR__NONE;
        t = 0;
        tail = C;
        for (s = ctx->free_head; s != HAIR__NONE && free_len < C; s = ctx->nodes[s].next_sibling, free_len++) {
            if (s != expect) {
                t = free_len;
                tail = s;
            }
            expect = s + 1;
        }
        if (!free_len || expect != C) {
            t = free_len;
            tail = C;
        }
    }
    at = chunk_begin(w, TAG_SLOT);
    hair__wr_u32(w, gen_span);
    hair__wr_u32(w, t);
    hair__wr_u32(w, tail);
    hair__wr_u32(w, 0);
    for (i = 0; i < gen_span; i++) hair__wr_u16(w, ctx->nodes[i].generation);
    for (s = ctx->free_head, i = 0; i < t; s = ctx->nodes[s].next_sibling, i++) hair__wr_u16(w, s);
    chunk_end(w, at);

    write_names(ctx, w);
    write_curls(ctx, w);
    write_frizz(ctx, w);

    if (ctx->root_count) { /* only models with explicit roots: others' files stay as they were */
        at = chunk_begin(w, TAG_ROOT);
        hair__roots_write(ctx, w);
        chunk_end(w, at);
    }

    at = w->at;
    hair__wr_u32(w, TAG_END);
    hair__wr_u32(w, 4);
    {
        uint32_t file_crc = hair__wr_fits(w) ? crc32_of(w->buf, at) : 0;
        unsigned char b[4];
        hair__put_u32(b, file_crc);
        hair__wr_u32(w, hair__wr_fits(w) ? crc32_of(b, 4) : 0);
        hair__wr_u32(w, file_crc);
    }
}

size_t hair_model_save_size(const hair_ctx *ctx)
{
    hair__wr w;
    if (!ctx) return 0;
    w.buf = 0;
    w.cap = 0;
    w.at = 0;
    write_model(ctx, &w);
    return w.at;
}

hair_result hair_model_save(const hair_ctx *ctx, void *buf, size_t cap, size_t *written, char *message, size_t message_cap)
{
    hair__wr w;
    mf_parse m;
    char why[HAIR__MESSAGE_BYTES];
    hair_result r;
    if (written) *written = 0;
    if (!ctx) return HAIR_E_ARGUMENT;
    if (ctx->update_open) return hair__fail(message, message_cap, HAIR_E_STATE, "hair_model_save: an update is open");
    w.buf = (unsigned char *)buf;
    w.cap = buf ? cap : 0;
    w.at = 0;
    if (!buf) {
        write_model(ctx, &w);
        if (written) *written = w.at;
        return HAIR_OK;
    }
    write_model(ctx, &w);
    if (written) *written = w.at;
    if (w.at > cap)
        return hair__fail(message, message_cap, HAIR_E_CAPACITY, "hair_model_save: the model needs %u bytes, the buffer has %u", (unsigned)w.at, (unsigned)cap);
    /* the saver checks its own output with the loader's parser: a file that
     * would not load is reported now, not when the work is needed (the
     * bytes are left in buf all the same) */
    r = mf_parse_all(&m, buf, w.at, why, sizeof why);
    if (r) return hair__fail(message, message_cap, HAIR_E_STATE, "hair_model_save: the written file fails validation (a libhair bug): %s", why);
    return HAIR_OK;
}
