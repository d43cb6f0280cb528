/* Every test file's table of tests, in the order they run. */
SUITE(abi_tests)
SUITE(trig_tests)
SUITE(curve_tests)
SUITE(gc_tests)
SUITE(scalp_tests)
SUITE(tree_tests)
SUITE(owner_tests)
SUITE(strand_tests)
SUITE(error_tests)
SUITE(example_tests)
SUITE(gallery_tests)
SUITE(edit_tests)
SUITE(undo_tests)
SUITE(select_tests)
SUITE(mesh_tests) /* issue 4 */
SUITE(cpt_tests) /* issue 4 */
SUITE(scalp_fit_tests) /* issue 4 */
SUITE(render_tests)
SUITE(model_io_tests) /* issue 8 */
SUITE(export_tests) /* issue 8 */
SUITE(import_tests) /* issue 8 */
