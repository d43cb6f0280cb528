/*
 * The reference-strand importers (import.c, import_strands.c,
 * import_tfx.c, import_hair.c): one layer of docs/architecture.md that
 * knows no context, only the caller's hair_ref_strands. Never installed.
 */
#ifndef HAIR_IMPORT_H
#define HAIR_IMPORT_H

#include "base.h"
#include "bytes.h"

/* One pass over a file: with out NULL it only validates and counts. */
typedef struct hair__imp {
    const unsigned char *p;
    size_t len;
    hair_import_desc d;
    char *msg;
    size_t msg_cap;
    hair_import_info info;
    hair_ref_strands *out; /* NULL: counting pass */
    uint32_t strand_points; /* points of the open strand */
    double strand_length;
    float prev[3];
    double zero_length; /* threshold, from the box of the counting pass */
} hair__imp;

/* The collector (import_strands.c); a reader reports a bad file with
 * hair__fail(m->msg, m->msg_cap, HAIR_E_FORMAT, ...). */
void hair__imp_strand_begin(hair__imp *m);
/* One point of the open strand, in file coordinates; `where` names it in
 * a message ("offset 1234" or "line 17"). rgb may be NULL. */
hair_result hair__imp_point(hair__imp *m, float x, float y, float z, const float *rgb, const char *where, uint32_t at);
/* Closes the open strand; uv may be NULL. */
void hair__imp_strand_end(hair__imp *m, const float *uv);

/* The readers, called by import.c: one pass over m->p each. */
hair_result hair__import_tfx(hair__imp *m);
hair_result hair__import_hair(hair__imp *m);
/* The buffer starts like a TressFX file: a 'version' line (ASCII, after
 * white space) or the f32 version 3.0 or 4.0 (binary). */
int hair__tfx_signature(const unsigned char *p, size_t len);
/* USC-HairSalon .data (import_usc.c): 1 when the counts account for every
 * byte (the layout has no signature). */
int hair__usc_detect(const unsigned char *p, size_t len);
hair_result hair__import_usc(hair__imp *m);

#endif /* HAIR_IMPORT_H */
