"""The public header documents every call: its table of contents matches its
sections, every declaration sits in its section, every fallible call lists the
codes it returns, the objects' sections say which threads may use them, the
struct ids are unique and the *_init calls take their configuration first.
Read through the bindings generator's own parser (tools/gen/gen_ffi.py)."""

import re

# Which section each function belongs in, by the first matching prefix.
SECTION_OF = [
    (("hair_result_str", "hair_version", "hair_abi_version", "hair_ctx_", "hair_model_clear", "hair_model_hash",
      "hair_model_get_stats"), "core"),
    (("hair_abi_struct_",), "abi"),
    (("hair_sin", "hair_cos", "hair_acos", "hair_atan2", "hair_expf"), "trig"),
    (("hair_scalp_mirror_plane", "hair_cluster_mirror"), "edit"),  # symmetry, beside the edits it serves
    (("hair_scalp_contour_init", "hair_contour_edit_init"), "tree"),
    (("hair_scalp_", "hair_density_", "hair_parting_"), "scalp"),
    (("hair_cluster_bind", "hair_cluster_curl", "hair_cluster_get_curl", "hair_curl_", "hair_cluster_release_temporary", "hair_cluster_temporary_binder",
      "hair_cluster_paste", "hair_edit_", "hair_cluster_set_frizz", "hair_cluster_get_frizz", "hair_frizz_", "hair_brush_"), "edit"),
    (("hair_cluster_visible", "hair_select_"), "select"),
    (("hair_cluster_", "hair_gc_", "hair_root_desc_", "hair_subdivide_desc_"), "tree"),
    (("hair_strand", "hair_update"), "strands"),
    (("hair_undo", "hair_redo"), "undo"),
    (("hair_mesh_",), "mesh"),
    (("hair_cpt_", "hair_collision_"), "cpt"),
    (("hair_lod_", "hair_shade", "hair_shadow_", "hair_order_", "hair_camera_", "hair_raster_", "hair_preview_"), "render"),
    (("hair_example_", "hair_style_"), "example"),
    (("hair_model_", "hair_format_", "hair_export", "hair_import", "hair_ref_strands_"), "io"),
    (("hair_fit",), "fit"),
]


def section_of(name):
    for prefixes, section in SECTION_OF:
        if name.startswith(prefixes):
            return section
    return None


def test_contents_match_the_sections(header):
    assert header.sections, "no section banners found"
    assert header.contents == header.sections
    assert [n for n, _s in header.sections] == list(range(1, len(header.sections) + 1))


def test_every_declaration_sits_in_its_section(header):
    misplaced = [(f.name, f.section, section_of(f.name)) for f in header.functions if f.section != section_of(f.name)]
    assert misplaced == [], "functions outside their section (name, in, belongs in)"
    for s in header.structs:
        users = {f.section for f in header.functions if any(p.base == s.name for p in f.params)}
        # or a struct of that section holds it (a report's rows)
        users |= {o.section for o in header.structs if any(d.base == s.name for d in o.fields)}
        assert s.section in users or s.name == "hair_cluster", f"struct {s.name} is in {s.section}, its calls in {users}"


def test_every_fallible_call_lists_its_codes(header):
    undocumented = []
    for f in header.functions:
        if f.ret.base != "hair_result":
            continue
        if not re.search(r"\bErrors\b[^.]*HAIR_E_\w+", f.comment):
            undocumented.append(f.name)
    assert undocumented == [], "hair_result calls whose comment has no 'Errors: HAIR_E_...'"


def test_the_objects_state_their_threads(header_text):
    sections = re.split(r"^/\* \d+\. ", header_text, flags=re.M)
    by_name = {s.split()[0].rstrip(":"): s for s in sections[1:]}
    for name in ("mesh", "cpt", "render", "strands"):
        assert "Threads:" in by_name[name] or "threads" in by_name[name], f"section {name} says nothing of threads"
    head = sections[0]
    assert "Threads:" in head


def test_struct_ids_are_unique_and_name_their_structs(header, gen_ffi):
    ids = [c for c in header.constants if c.name.startswith("HAIR_STRUCT_")]
    assert len({c.value for c in ids}) == len(ids)
    assert all(c.section == "abi" for c in ids), "struct ids outside the abi block"
    assert gen_ffi.check_header(header) == []


def test_init_calls_take_their_configuration_first(header):
    for f in header.functions:
        if not f.name.endswith("_init") or f.ret.base != "hair_result":
            continue
        tail = [(p.base, p.stars, p.name) for p in f.params[-3:]]
        assert tail[0][:2] == ("void", 1) and tail[1][0] == "size_t" and tail[2][1] == 2, f"{f.name}: ends ({tail}), not (mem, bytes, out)"


def test_calls_that_only_read_a_context_take_it_const(header):
    for name in ("hair_model_save", "hair_export", "hair_model_save_size", "hair_shade", "hair_order_segments", "hair_preview_render"):
        f = next(f for f in header.functions if f.name == name)
        ctx = [p for p in f.params if p.base == "hair_ctx"]
        assert ctx and ctx[0].const, f"{name} takes a non-const context"
