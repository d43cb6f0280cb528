# libhair — build, test, bench, install. `make help` lists the targets.

CC       ?= cc
CXX      ?= c++
AR       ?= ar
PREFIX   ?= /usr/local
DESTDIR  ?=
BUILD    ?= build
# The Python the bindings' tests and bench run with.
PYTHON   ?= python3
# Optimisation and target for the library. -O3 lets the compiler vectorise
# the strand, shading and ordering loops (measured: update 2.1 -> 1.7 ms,
# shading 5.9 -> 2.4 ms on the Table 1 load). The default target is the
# portable x86-64 baseline; ARCH=-march=native builds for this machine only.
OPT      ?= -O3
ARCH     ?=

VERSION  := 0.1.0
SONAME   := libhair.so.0

# ---- flags: every C file of the project is built with BASE_CFLAGS --------
# (CPPFLAGS, CFLAGS and LDFLAGS from the command line or a packager are
# added to every compile and link)

WARN        := -Wall -Wextra -pedantic -Werror -Wshadow -Wstrict-prototypes -Wmissing-prototypes
BASE_CFLAGS := -std=c99 $(WARN) -Ilibhair/include $(CPPFLAGS) $(CFLAGS)
# How libhair's floating point is compiled, wherever its sources are: no
# FMA contraction, so results do not change between compilers and targets;
# -fno-math-errno lets sqrtf compile to one instruction (libhair calls no
# libm function); -fno-trapping-math (clang's default) lets gcc vectorise
# loops with selects. None of them changes a value: every result stays IEEE
# single precision, rounded as written.
LIB_FP      := -ffp-contract=off -fno-math-errno -fno-trapping-math
LIB_CFLAGS  := $(BASE_CFLAGS) $(OPT) $(ARCH) $(LIB_FP) -fPIC -fvisibility=hidden
# The programs around the library (tests, bench, tools, demo): POSIX, stdio.
APP_CFLAGS  := $(BASE_CFLAGS) -O2 -D_DEFAULT_SOURCE
# The C tests also see libhair's internal headers (libhair/src/*.h).
TEST_CFLAGS := $(APP_CFLAGS) -g -Wno-missing-prototypes -Ilibhair/src
SAN_FLAGS   := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

LIB_SRC  := $(wildcard libhair/src/*.c)
LIB_OBJ  := $(patsubst libhair/src/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))
LIB_HDR  := libhair/include/hair/hair.h libhair/src/trig_tables.inc $(wildcard libhair/src/*.h)

# common/: files the tool, the demo and the benches share (atomic writes,
# the fit-error colours, PNG and EXR images, timing)
COMMON_FILES  := common/atomic_file.c common/error_ramp.c
COMMON_IMAGE  := common/image_png.c common/image_exr.c
COMMON_TIMING := common/timing.c
COMMON_HEAD   := common/head_file.c
COMMON_HDR    := $(wildcard common/*.h)
IMAGE_LIBS    := -lpng -lOpenEXRCore -lm
# the API sequence decoder: the libFuzzer target fuzz_api.c and the C tests' driver
API_SEQ_SRC := tests/fuzz/api_sequence.c

# Debian packages the build and tests need; installed when missing (as root).
DEB_PACKAGES := gcc g++ make libc6-dev binutils pkg-config libpng-dev libopenexr-dev
# python3-venv: make bench-plot's virtual environment (matplotlib)
DEB_PACKAGES += python3-venv
# clang: the library built by a second compiler must make the same strands
# (tests/check-compilers.sh); make fuzz uses it too
DEB_PACKAGES += clang
# the demo (make demo/run/test): GLFW, Dear ImGui with its backends, libepoxy, Xvfb and Mesa for headless runs
DEB_PACKAGES += libglfw3-dev libimgui-dev libepoxy-dev xvfb xauth libgl1-mesa-dri
# the demo's window test drives its real menus with xdotool
DEB_PACKAGES += xdotool
# the demo's 3D mice and pen tablets (HIDAPI=0 builds without)
DEB_PACKAGES += libhidapi-dev

.PHONY: all lib tools demo examples run install uninstall check test test-core test-demo bench bench-plot bench-python bench-demo \
        fuzz tables render-references pictures deps pydeps help clean FORCE

all: lib

help:
	@echo "libhair $(VERSION) — targets:"
	@echo "  make lib        build $(BUILD)/libhair.a and $(BUILD)/libhair.so"
	@echo "  make tools      build $(BUILD)/hair, the command-line tool (hair render, export, info, validate)"
	@echo "  make demo       build $(BUILD)/hair-demo (CIMGUI=DIR links a real cimgui instead of the shim;"
	@echo "                  HIDAPI=0 builds it without hidapi: no 3D mice or pen tablets but replayed ones)"
	@echo "  make examples   build $(BUILD)/example-basic and $(BUILD)/hair-engine, the engine example (examples/engine)"
	@echo "  make run        build and open the sculpting demo ($(BUILD)/hair-demo): the default style on the scanned head"
	@echo "  make check      build and test the library, the tool and the bindings; installs nothing (no apt, no pip,"
	@echo "                  no staging install): for packagers and engines"
	@echo "  make test-core  make check, after installing missing packages (deps, pydeps), plus make install into a staging directory"
	@echo "  make test-demo  the sculpting demo's tests under Xvfb, and its device layer's tests and fuzz slices"
	@echo "  make test       everything: test-core and test-demo; the C tests under ASan+UBSan, threaded updates and a preview's tiles under TSan"
	@echo "                  (HAIR_TEST_NO_SKIP=1: a test that would skip fails instead, as in CI)"
	@echo "  make bench      build $(BUILD)/hair-bench, hair-bench-brush, hair-bench-cpt, hair-bench-fit and hair-bench-devices and run them"
	@echo "                  (one JSON object per line; hair-bench --list: the update bench's cases)"
	@echo "  make bench-plot hair-bench --sweep (strands 1k-200k, segments 8-128, threads 1..cores) plotted into docs/images (matplotlib in a venv)"
	@echo "  make bench-python  full update through the Python bindings beside the C bench (JSON lines)"
	@echo "  make bench-demo frames per second of the demo under Xvfb (JSON lines): the paper's setting (BENCH_STRANDS=40000 for"
	@echo "                  1.2 M segments), and a drag of the default model with the level of detail on and off"
	@echo "  make fuzz       build each tests/fuzz/fuzz_*.c with libFuzzer (installs clang) and run it FUZZ_SECONDS=$(FUZZ_SECONDS)"
	@echo "                  (FUZZ_ONLY=\"pen_report hid_recording\" runs only those; fuzz_api: sequences of API calls,"
	@echo "                  checked call by call)"
	@echo "  make install    install header, libraries and hair.pc (PREFIX=$(PREFIX) DESTDIR=)"
	@echo "  make uninstall  remove what install put there"
	@echo "  make tables     regenerate libhair/src/trig_tables.inc"
	@echo "  make render-references  rewrite the regression pictures in tests/data/render (the tests only read them)"
	@echo "  make pictures   redraw the README's pictures in docs/images with build/hair render (gallery, Figure 1, edits, lights)"
	@echo "  make deps       install missing Debian packages ($(DEB_PACKAGES))"
	@echo "  make pydeps     install numpy, pytest (and usd-core, optional) with pip for $(PYTHON) when they are missing"
	@echo "  pip install ./bindings/python   the Python package libhair (builds libhair.so into it)"
	@echo "  make clean      remove $(BUILD)/"
	@echo "Variables: OPT=$(OPT) ARCH=$(ARCH) (e.g. ARCH=-march=native) CC=$(CC) PYTHON=$(PYTHON) HIDAPI=$(HIDAPI) CFLAGS= LDFLAGS="

# ---- Debian and Python packages -------------------------------------------

deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	  else \
	    echo "missing Debian packages; run: sudo apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi

# Python modules the bindings' tests need, from PyPI, only when missing
# (a Python that refuses pip for an externally managed environment is asked
# again with --break-system-packages).
PY_MODULES := numpy pytest

pydeps:
	@for m in $(PY_MODULES); do \
	  $(PYTHON) -c "import $$m" 2>/dev/null && continue; \
	  echo "installing $$m for $(PYTHON)"; \
	  $(PYTHON) -m pip install -q --disable-pip-version-check $$m 2>/dev/null || \
	  $(PYTHON) -m pip install -q --disable-pip-version-check --break-system-packages $$m || exit 1; \
	done
	@# usd-core (module pxr) opens the .usda exports in the tests; optional:
	@# without it (no PyPI, no wheel for this Python) those tests skip
	@$(PYTHON) -c "import pxr" 2>/dev/null || { echo "installing usd-core for $(PYTHON)"; \
	  $(PYTHON) -m pip install -q --disable-pip-version-check usd-core 2>/dev/null || \
	  $(PYTHON) -m pip install -q --disable-pip-version-check --break-system-packages usd-core 2>/dev/null || \
	  echo "usd-core is not installable here: the .usda tests will skip"; }

# ---- library --------------------------------------------------------------

lib: $(BUILD)/libhair.a $(BUILD)/libhair.so

$(BUILD)/obj/%.o: libhair/src/%.c $(LIB_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(LIB_CFLAGS) -c $< -o $@

$(BUILD)/libhair.a: $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/libhair.so: $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) -Wl,--no-undefined $(LDFLAGS) -o $@ $^ -lc

tables:
	@mkdir -p $(BUILD)
	$(CC) -O2 -o $(BUILD)/gen-trig-tables tools/gen/gen_trig_tables.c -lm
	$(BUILD)/gen-trig-tables > libhair/src/trig_tables.inc

# ---- install --------------------------------------------------------------

# hair.pc names the prefix: $(BUILD)/install-prefix holds the one it was
# made for and changes (so hair.pc is made again) only when PREFIX does.
$(BUILD)/install-prefix: FORCE
	@mkdir -p $(BUILD)
	@echo '$(PREFIX)' | cmp -s - $@ || echo '$(PREFIX)' > $@

$(BUILD)/hair.pc: $(BUILD)/install-prefix Makefile
	@printf 'prefix=%s\nexec_prefix=$${prefix}\nlibdir=$${exec_prefix}/lib\nincludedir=$${prefix}/include\n\nName: hair\nDescription: multiresolution hair modeling (Kim & Neumann 2002)\nVersion: %s\nLibs: -L$${libdir} -lhair\nCflags: -I$${includedir}\n' \
	  '$(PREFIX)' '$(VERSION)' > $@

install: lib $(BUILD)/hair.pc
	install -d $(DESTDIR)$(PREFIX)/include/hair $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 libhair/include/hair/hair.h $(DESTDIR)$(PREFIX)/include/hair/hair.h
	install -m 644 $(BUILD)/libhair.a $(DESTDIR)$(PREFIX)/lib/libhair.a
	install -m 755 $(BUILD)/libhair.so $(DESTDIR)$(PREFIX)/lib/libhair.so.$(VERSION)
	ln -sf libhair.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(PREFIX)/lib/libhair.so
	install -m 644 $(BUILD)/hair.pc $(DESTDIR)$(PREFIX)/lib/pkgconfig/hair.pc

uninstall:
	rm -f $(DESTDIR)$(PREFIX)/include/hair/hair.h $(DESTDIR)$(PREFIX)/lib/libhair.a \
	      $(DESTDIR)$(PREFIX)/lib/libhair.so $(DESTDIR)$(PREFIX)/lib/$(SONAME) \
	      $(DESTDIR)$(PREFIX)/lib/libhair.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/pkgconfig/hair.pc
	-rmdir $(DESTDIR)$(PREFIX)/include/hair

# ---- the command-line tool (outside libhair: it may use stdio, libpng, OpenEXR) ----

TOOLS_SRC := $(wildcard tools/hair/*.c) $(COMMON_FILES) $(COMMON_IMAGE) $(COMMON_HEAD)
TOOLS_HDR := $(wildcard tools/hair/*.h) $(COMMON_HDR)

tools: deps $(BUILD)/hair

$(BUILD)/hair: $(TOOLS_SRC) $(TOOLS_HDR) $(BUILD)/libhair.a
	$(CC) $(APP_CFLAGS) $(LDFLAGS) -o $@ $(TOOLS_SRC) $(BUILD)/libhair.a $(IMAGE_LIBS) -pthread

# ---- the sculpting demo (demo/) --------------------------------------------
# C99 + GLFW 3 + libepoxy + OpenGL 2.1; Dear ImGui (Debian's libimgui, which
# holds the GLFW and OpenGL 2 backends) through demo/cimgui_shim.cpp, whose C
# functions keep cimgui's names. CIMGUI=DIR builds against a real cimgui
# instead (DIR holding cimgui.h, cimgui_impl.h and libcimgui built with the
# GLFW and OpenGL 2 backends); the shim is then left out. An optional part
# adds its sources, flags and libraries to DEMO_SRC, DEMO_CFLAGS, DEMO_LIBS.
DEMO_SRC := $(wildcard demo/*.c) $(COMMON_FILES) $(COMMON_IMAGE) $(COMMON_TIMING) $(COMMON_HEAD)
DEMO_HDR := $(wildcard demo/*.h) $(COMMON_HDR)
ifeq ($(CIMGUI),)
DEMO_IMGUI_OBJ := $(BUILD)/demo/cimgui_shim.o
DEMO_IMGUI_CFLAGS :=
DEMO_IMGUI_LIBS = $(shell pkg-config --libs imgui)
else
DEMO_IMGUI_OBJ :=
DEMO_IMGUI_CFLAGS := -DHAIR_DEMO_CIMGUI -I$(CIMGUI)
DEMO_IMGUI_LIBS := -L$(CIMGUI) -lcimgui
endif
DEMO_CFLAGS = $(APP_CFLAGS) $(DEMO_IMGUI_CFLAGS) $(shell pkg-config --cflags glfw3 epoxy)
DEMO_LIBS = $(DEMO_IMGUI_LIBS) $(shell pkg-config --libs glfw3 epoxy) -lGL $(IMAGE_LIBS) -lstdc++ -pthread

# 3D mice and pen tablets: the report layer in demo/devices/ is pure C (no
# hidapi, no GL), linked by the device tests, fuzzers and bench too; hidapi
# (hidraw backend) is used by demo/hid_transport.c only, left out by HIDAPI=0.
HIDAPI ?= 1
DEVICES_SRC := $(wildcard demo/devices/*.c)
DEVICES_HDR := $(wildcard demo/devices/*.h)
DEMO_SRC += $(DEVICES_SRC)
DEMO_HDR += $(DEVICES_HDR)
ifeq ($(HIDAPI),0)
HIDAPI_CFLAGS :=
HIDAPI_LIBS :=
else
HIDAPI_CFLAGS = -DHAIR_DEMO_HIDAPI $(shell pkg-config --cflags hidapi-hidraw)
HIDAPI_LIBS = $(shell pkg-config --libs hidapi-hidraw)
endif
DEMO_CFLAGS += $(HIDAPI_CFLAGS)
DEMO_LIBS += $(HIDAPI_LIBS)

# the demo is built again when HIDAPI or CIMGUI change between runs
$(BUILD)/demo/options: FORCE
	@mkdir -p $(dir $@)
	@echo 'HIDAPI=$(HIDAPI) CIMGUI=$(CIMGUI)' | cmp -s - $@ || echo 'HIDAPI=$(HIDAPI) CIMGUI=$(CIMGUI)' > $@
$(BUILD)/hair-demo: $(BUILD)/demo/options

demo: deps $(BUILD)/hair-demo

run: deps $(BUILD)/hair-demo
	$(BUILD)/hair-demo

$(BUILD)/demo/cimgui_shim.o: demo/cimgui_shim.cpp demo/cimgui_shim.h
	@mkdir -p $(dir $@)
	$(CXX) -std=c++11 -O2 -Wall -Wextra -Werror $(CPPFLAGS) $(CXXFLAGS) $(shell pkg-config --cflags imgui) -c $< -o $@

$(BUILD)/hair-demo: $(DEMO_SRC) $(DEMO_HDR) $(DEMO_IMGUI_OBJ) $(BUILD)/libhair.a
	$(CC) $(DEMO_CFLAGS) $(LDFLAGS) -o $@ $(DEMO_SRC) $(DEMO_IMGUI_OBJ) $(BUILD)/libhair.a $(DEMO_LIBS)

# BENCH_STRANDS=40000 is the 1.2 M-segment setting (30 segments each)
BENCH_STRANDS ?= 5000
# paper: the paper's setting, 512 x 512, every frame whole; drag: a drag of
# the default model (10,000 x 40) at 1280 x 800 with the panels, the level
# of detail on and off, and how long the still view takes to converge
bench-demo: deps $(BUILD)/hair-demo
	xvfb-run -a -s "-screen 0 800x600x24" $(BUILD)/hair-demo --bench paper --bench-strands $(BENCH_STRANDS)
	xvfb-run -a -s "-screen 0 1920x1200x24" $(BUILD)/hair-demo --bench drag

# ---- tests ----------------------------------------------------------------
# tests/run-all.sh runs groups of suites (library, tools, bindings, install,
# demo) and prints the closing line "N passed, N failed, N skipped".

TEST_SRC := $(wildcard tests/test_*.c) tests/main.c tests/support.c tests/reference.c tests/geom.c tests/render_pictures.c \
            tests/raster_reference.c $(API_SEQ_SRC)
TEST_HDR := $(wildcard tests/*.h) tests/fuzz/api_sequence.h

# The tests include the bench's scalar reference update (tests/test_bench.c
# checks that it makes the library's strands).
TEST_BENCH := bench/reference_update.c

$(BUILD)/hair-tests: $(TEST_SRC) $(TEST_HDR) $(TEST_BENCH) bench/reference_update.h $(BUILD)/libhair.a
	$(CC) $(TEST_CFLAGS) $(LDFLAGS) -o $@ $(TEST_SRC) $(TEST_BENCH) $(BUILD)/libhair.a -lm -lpthread

# The same tests against the library sources, under ASan+UBSan, in the
# debug layout: guard words between the context's pools (HAIR_DEBUG_GUARDS),
# checked after every call that takes a context (tests/gen-guarded-calls.sh
# writes the wrappers from hair.h), so an overflow inside the caller's block,
# where ASan cannot see, fails the test that made it.
$(BUILD)/asan/guarded_calls.h: libhair/include/hair/hair.h tests/gen-guarded-calls.sh
	@mkdir -p $(dir $@)
	sh tests/gen-guarded-calls.sh libhair/include/hair/hair.h > $@.tmp && mv $@.tmp $@

$(BUILD)/asan/hair-tests: $(TEST_SRC) $(TEST_HDR) $(TEST_BENCH) $(LIB_SRC) $(LIB_HDR) $(BUILD)/asan/guarded_calls.h
	@mkdir -p $(dir $@)
	$(CC) $(TEST_CFLAGS) -O1 $(LIB_FP) $(SAN_FLAGS) -DHAIR_DEBUG_GUARDS -I$(BUILD)/asan $(LDFLAGS) \
	  -o $@ $(TEST_SRC) $(TEST_BENCH) $(LIB_SRC) -lm -lpthread

# The threaded update (drag steps on 4 threads) against the library
# sources, under ThreadSanitizer.
$(BUILD)/tsan/update-threads: tests/tsan/update_threads.c $(LIB_SRC) $(LIB_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(APP_CFLAGS) -O1 -g $(LIB_FP) -fsanitize=thread $(LDFLAGS) -o $@ tests/tsan/update_threads.c $(LIB_SRC) -lpthread

# A preview's tiles drawn on 4 threads, under ThreadSanitizer.
$(BUILD)/tsan/raster-tiles: tests/tsan/raster_tiles.c $(LIB_SRC) $(LIB_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(APP_CFLAGS) -O1 -g $(LIB_FP) -fsanitize=thread $(LDFLAGS) -o $@ tests/tsan/raster_tiles.c $(LIB_SRC) -lpthread

$(BUILD)/example-basic: examples/basic.c $(BUILD)/libhair.a
	$(CC) $(BASE_CFLAGS) -O2 $(LDFLAGS) -o $@ $< $(BUILD)/libhair.a

# The engine example (examples/engine/README.md): a runtime context, a job
# system, level of detail, strands streamed into an OpenGL 3.3 core vertex
# buffer (GLFW + libepoxy, as the demo).
ENGINE_SRC := $(wildcard examples/engine/*.c) $(COMMON_IMAGE) $(COMMON_TIMING)
ENGINE_HDR := $(wildcard examples/engine/*.h) $(COMMON_HDR)

$(BUILD)/hair-engine: $(ENGINE_SRC) $(ENGINE_HDR) $(BUILD)/libhair.a
	$(CC) $(APP_CFLAGS) $(shell pkg-config --cflags glfw3 epoxy) $(LDFLAGS) -o $@ $(ENGINE_SRC) $(BUILD)/libhair.a \
	  $(shell pkg-config --libs glfw3 epoxy) -lGL $(IMAGE_LIBS) -pthread

examples: deps $(BUILD)/example-basic $(BUILD)/hair-engine

$(BUILD)/tools-tests: tests/tools/test_tools.c $(COMMON_FILES) $(COMMON_IMAGE) $(COMMON_HDR)
	$(CC) $(APP_CFLAGS) -O1 -g -Wno-missing-prototypes $(LDFLAGS) -o $@ tests/tools/test_tools.c $(COMMON_FILES) $(COMMON_IMAGE) $(IMAGE_LIBS)

# the demo's level of detail (pure logic) against a simulated renderer
$(BUILD)/demo/test-view-lod: tests/demo/test_view_lod.c demo/view_lod.c demo/view_lod.h
	@mkdir -p $(dir $@)
	$(CC) $(APP_CFLAGS) -O1 -g $(LDFLAGS) -o $@ tests/demo/test_view_lod.c demo/view_lod.c -lm

$(BUILD)/demo/compare-shots: tests/demo/compare_shots.c $(COMMON_IMAGE) $(COMMON_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(APP_CFLAGS) -O1 $(LDFLAGS) -o $@ tests/demo/compare_shots.c $(COMMON_IMAGE) $(IMAGE_LIBS)

# The regression pictures the render tests compare against; written only
# here, on purpose, in a commit that says why the new pictures are right.
# --check compares a build with them (tests/check-picture-mutations.sh).
$(BUILD)/gen-render-references: tests/gen_render_references.c tests/render_pictures.c tests/render_pictures.h $(BUILD)/libhair.a
	$(CC) $(APP_CFLAGS) -Itests $(LDFLAGS) -o $@ tests/gen_render_references.c tests/render_pictures.c $(BUILD)/libhair.a -lm

render-references: $(BUILD)/gen-render-references
	$(BUILD)/gen-render-references tests/data/render

# The README's pictures in docs/images, drawn by `hair render` (the list is
# in tools/gen/make_pictures.sh); checked in, and compared with fresh ones by
# the bindings' test_pictures.py.
pictures: pydeps $(BUILD)/hair $(BUILD)/libhair.so
	PYTHON="$(PYTHON)" sh tools/gen/make_pictures.sh $(BUILD) docs/images

CORE_PROGRAMS := lib $(BUILD)/hair-tests $(BUILD)/asan/hair-tests $(BUILD)/tsan/update-threads $(BUILD)/tsan/raster-tiles \
                 $(BUILD)/example-basic $(BUILD)/hair-bench $(BUILD)/hair-bench-brush $(BUILD)/hair-bench-cpt $(BUILD)/hair-bench-fit \
                 $(BUILD)/hair $(BUILD)/tools-tests $(BUILD)/gen-render-references
# The demo's device layer (demo/devices): its tests (tests/devices, the
# fixtures in tests/data/devices), plain and under ASan+UBSan, and a bounded
# slice of each device fuzz target (its seeds and 20,000 fixed mutations,
# tests/fuzz/slice_main.c) under ASan+UBSan; `make fuzz` runs them open-ended.
DEVICE_TEST_SRC := $(wildcard tests/devices/*.c)
DEVICE_TEST_HDR := $(wildcard tests/devices/*.h) tests/test.h
DEVICE_FUZZ := report_descriptor spacemouse_report pen_report hid_recording device_settings
DEVICE_CFLAGS := $(APP_CFLAGS) -g -Idemo/devices

$(BUILD)/device-tests: $(DEVICE_TEST_SRC) $(DEVICE_TEST_HDR) $(DEVICES_SRC) $(DEVICES_HDR)
	$(CC) $(DEVICE_CFLAGS) -Wno-missing-prototypes $(LDFLAGS) -o $@ $(DEVICE_TEST_SRC) $(DEVICES_SRC) -lm

$(BUILD)/asan/device-tests: $(DEVICE_TEST_SRC) $(DEVICE_TEST_HDR) $(DEVICES_SRC) $(DEVICES_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(DEVICE_CFLAGS) -Wno-missing-prototypes -O1 $(SAN_FLAGS) $(LDFLAGS) -o $@ $(DEVICE_TEST_SRC) $(DEVICES_SRC) -lm

$(BUILD)/fuzz-slice/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/slice_main.c tests/fuzz/device_input.h $(DEVICES_SRC) $(DEVICES_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(DEVICE_CFLAGS) -O1 $(SAN_FLAGS) $(LDFLAGS) -o $@ $< tests/fuzz/slice_main.c $(DEVICES_SRC) -lm

DEMO_PROGRAMS := $(BUILD)/hair-demo $(BUILD)/demo/compare-shots $(BUILD)/demo/test-view-lod $(BUILD)/device-tests $(BUILD)/asan/device-tests \
                 $(patsubst %,$(BUILD)/fuzz-slice/fuzz_%,$(DEVICE_FUZZ)) $(BUILD)/hair-engine $(BUILD)/hair
RUN_TESTS = BUILD=$(BUILD) CC="$(CC)" CXX="$(CXX)" PYTHON="$(PYTHON)" LIB_FLAGS="$(OPT) $(LIB_FP)" LIB_CFLAGS="$(LIB_CFLAGS)" sh tests/run-all.sh

check: $(CORE_PROGRAMS)
	@$(RUN_TESTS) library tools bindings

test-core: deps pydeps $(CORE_PROGRAMS)
	@$(RUN_TESTS) library tools bindings install

test-demo: deps $(DEMO_PROGRAMS)
	@$(RUN_TESTS) demo

test: deps pydeps $(CORE_PROGRAMS) $(DEMO_PROGRAMS)
	@$(RUN_TESTS) library tools bindings install demo

# ---- bench ----------------------------------------------------------------

BENCH_COMMON := bench/bench_update.c bench/bench_util.c
BENCH_HDR := $(wildcard bench/*.h)

# The scalar reference update is compiled as the library is (its
# optimisation, target and floating-point flags), so that the ratio of the
# two measures the library's design, not the compiler's.
$(BUILD)/bench/reference_update.o: bench/reference_update.c bench/reference_update.h libhair/include/hair/hair.h
	@mkdir -p $(dir $@)
	$(CC) $(BASE_CFLAGS) $(OPT) $(ARCH) $(LIB_FP) -c $< -o $@

BENCH_DEPS := $(BENCH_COMMON) $(BENCH_HDR) $(BUILD)/bench/reference_update.o $(COMMON_TIMING) $(COMMON_HDR) $(BUILD)/libhair.a
BENCH_LINK := $(BENCH_COMMON) $(COMMON_TIMING) $(BUILD)/bench/reference_update.o $(BUILD)/libhair.a -lpthread -lm

# (the preview's draw beside tests/raster_reference.c's renderers)
$(BUILD)/hair-bench: bench/bench.c $(BENCH_DEPS) tests/raster_reference.c tests/raster_reference.h
	$(CC) $(APP_CFLAGS) -Itests $(LDFLAGS) -o $@ bench/bench.c tests/raster_reference.c $(BENCH_LINK)

# brush strokes and frizz, each sample's update beside the full update
$(BUILD)/hair-bench-brush: bench/bench_brush.c $(BENCH_DEPS)
	$(CC) $(APP_CFLAGS) $(LDFLAGS) -o $@ bench/bench_brush.c $(BENCH_LINK)

# CPT build, lookup and avoidance figures (paper §5.4)
$(BUILD)/hair-bench-cpt: bench/bench_cpt.c bench/bench_util.c bench/bench_util.h $(COMMON_TIMING) $(COMMON_HDR) $(BUILD)/libhair.a
	$(CC) $(APP_CFLAGS) $(LDFLAGS) -o $@ bench/bench_cpt.c bench/bench_util.c $(COMMON_TIMING) $(BUILD)/libhair.a -lpthread

# fitting hair trees to the shared hair files (hair_fit, §8): time and error per file
$(BUILD)/hair-bench-fit: bench/bench_fit.c $(COMMON_TIMING) $(COMMON_HDR) $(BUILD)/libhair.a
	$(CC) $(APP_CFLAGS) $(LDFLAGS) -o $@ bench/bench_fit.c $(COMMON_TIMING) $(BUILD)/libhair.a

# the demo's report parsing rates, and what looking for devices costs
$(BUILD)/hair-bench-devices: bench/bench_devices.c $(DEVICES_SRC) $(DEVICES_HDR) $(BUILD)/demo/options
	$(CC) $(DEVICE_CFLAGS) $(HIDAPI_CFLAGS) $(LDFLAGS) -o $@ bench/bench_devices.c $(DEVICES_SRC) $(HIDAPI_LIBS) -lm

bench: $(BUILD)/hair-bench $(BUILD)/hair-bench-brush $(BUILD)/hair-bench-cpt $(BUILD)/hair-bench-fit $(BUILD)/hair-bench-devices
	$(BUILD)/hair-bench
	$(BUILD)/hair-bench-brush
	$(BUILD)/hair-bench-cpt
	$(BUILD)/hair-bench-fit
	$(BUILD)/hair-bench-devices

# The update swept over strands, segments and threads, plotted with
# matplotlib from a virtual environment made here (python3-venv), into
# docs/images (the README shows them). SWEEP_RUNS runs a point.
SWEEP_RUNS ?= 7
BENCH_VENV := $(BUILD)/bench-venv
$(BENCH_VENV)/ready:
	$(PYTHON) -m venv $(BENCH_VENV)
	$(BENCH_VENV)/bin/python -m pip install -q --disable-pip-version-check matplotlib
	@touch $@

bench-plot: deps $(BUILD)/hair-bench $(BENCH_VENV)/ready
	$(BUILD)/hair-bench --sweep --json --runs $(SWEEP_RUNS) > $(BUILD)/sweep.json
	$(BENCH_VENV)/bin/python bench/plot_sweep.py $(BUILD)/sweep.json docs/images

bench-python: pydeps $(BUILD)/libhair.so $(BUILD)/hair-bench
	LIBHAIR_LIBRARY=$(abspath $(BUILD))/libhair.so $(PYTHON) bindings/python/bench_update.py --c-bench $(BUILD)/hair-bench

# ---- fuzzing: every tests/fuzz/fuzz_NAME.c (the library's parsers, sequences
# of API calls and the demo's device layer), seeds in tests/fuzz/corpus/NAME,
# dictionary tests/fuzz/NAME.dict and libFuzzer flags tests/fuzz/NAME.options
# when present; FUZZ_SECONDS each; built with the guard words (HAIR_DEBUG_GUARDS) ----
FUZZ_SECONDS ?= 30
FUZZ_SRC := $(if $(FUZZ_ONLY),$(patsubst %,tests/fuzz/fuzz_%.c,$(FUZZ_ONLY)),$(wildcard tests/fuzz/fuzz_*.c))

fuzz:
	@command -v clang >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang; } || { echo "fuzz needs clang: apt-get install clang"; exit 1; }
	@mkdir -p $(BUILD)/fuzz
	@set -e; for src in $(FUZZ_SRC); do \
	  name=$$(basename $$src .c); short=$${name#fuzz_}; \
	  echo "== $$name ($(FUZZ_SECONDS) s)"; \
	  clang -std=c99 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(LIB_FP) \
	    -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION -DHAIR_DEBUG_GUARDS -Ilibhair/include -Ilibhair/src -Idemo/devices \
	    -o $(BUILD)/fuzz/$$name $$src $(API_SEQ_SRC) $(LIB_SRC) $(DEVICES_SRC) -lm; \
	  mkdir -p $(BUILD)/fuzz/corpus-$$short; \
	  dict=""; [ -f tests/fuzz/$$short.dict ] && dict="-dict=tests/fuzz/$$short.dict"; \
	  seeds=""; [ -d tests/fuzz/corpus/$$short ] && seeds="tests/fuzz/corpus/$$short"; \
	  opts=""; [ -f tests/fuzz/$$short.options ] && opts=$$(cat tests/fuzz/$$short.options); \
	  $(BUILD)/fuzz/$$name -max_total_time=$(FUZZ_SECONDS) -artifact_prefix=$(BUILD)/fuzz/$$name- $$dict $$opts $(BUILD)/fuzz/corpus-$$short $$seeds; \
	done

clean:
	rm -rf $(BUILD)
