/* libFuzzer target: the OBJ parser (hair_mesh_parse_obj) on arbitrary
 * bytes, then the CPT and scalp-fitting queries on whatever it accepted.
 * The input is copied to a buffer of exactly its size so any over-read
 * trips ASan. */
#include <hair/hair.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static void *block;
    static hair_mesh *mesh;
    char *buf = malloc(size ? size : 1);
    uint32_t nv, nt;
    if (!buf) return 0;
    memcpy(buf, data, size);
    hair_mesh_obj_counts(buf, size, &nv, &nt);
    if (!mesh) {
        size_t bytes = hair_mesh_size(256, 256);
        block = malloc(bytes);
        if (hair_mesh_init(256, 256, block, bytes, &mesh) != HAIR_OK) abort();
    }
    if (hair_mesh_parse_obj(mesh, buf, size, NULL) == HAIR_OK) {
        hair_mesh_info in;
        float p[3] = {0, 0, 0}, q[3], d;
        hair_mesh_get_info(mesh, &in);
        if (in.triangle_count == 0) abort();
        hair_mesh_closest_point(mesh, p, q, NULL, &d);
    } else if (hair_mesh_message(mesh)[0] == 0) {
        abort(); /* every failure says why */
    }
    free(buf);
    return 0;
}
