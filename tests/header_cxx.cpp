// The public header must compile as C++ (engines are often C++).
#include <hair/hair.h>

static_assert(sizeof(hair_cluster) == 4, "handles are 32 bits");

int main()
{
    hair_ctx_desc d;
    hair_ctx_desc_init(&d);
    return hair_ctx_size(&d) > 0 ? 0 : 1;
}
