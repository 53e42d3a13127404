# Thin wrapper over CMake: the two commands of the README, plus install,
# bench and package.
BUILD ?= build
JOBS ?= 2
PREFIX ?= /usr/local

# One configure line for every target and for the README's plain
# `cmake -S . -B build`: no generator is forced. A new build tree gets Ninja
# when it is installed (CMAKE_GENERATOR only applies to a tree that has no
# cache yet); an existing tree keeps whatever generator made it.
ifeq ($(origin CMAKE_GENERATOR),undefined)
  ifneq ($(shell command -v ninja 2>/dev/null),)
    export CMAKE_GENERATOR := Ninja
  endif
endif
CONFIGURE = cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

.PHONY: course test build configure bench install package clean

configure:
	tools/setup-deps.sh build
	$(CONFIGURE)

# Everything: libraries, examples, and the tests when GoogleTest is there.
build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job: render the course's examples to out/ (Part I listings on
# softgl's GL) and out/part2/ (the Part II raster algorithms). Builds the
# libraries and the two programs only, not the test suite. The Part I run
# also traces frame 2, the transformed-triangle figure (alpha = 30...330),
# for the pipeline inspector's page (docs/INSPECTOR.md).
course: configure
	cmake --build $(BUILD) -j $(JOBS) --target softgl_runtime softgl_course softgl_course_part2
	SOFTGL_TRACE=out/03_transformed_triangle.trace.json SOFTGL_TRACE_FRAMES=2 $(BUILD)/bin/softgl_course out
	tools/softgl-inspect out/03_transformed_triangle.trace.json -o out/03_transformed_triangle_inspector.html
	mkdir -p out/part2
	$(BUILD)/bin/softgl_course_part2 out/part2

# Every test: unit, reference-vs-Mesa and client tests, then the unit
# tests again with softgl built under AddressSanitizer + UBSan.
ASAN_BUILD ?= build-asan
test:
	tools/setup-deps.sh test
	$(CONFIGURE) -DSOFTGL_WERROR=ON
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DSOFTGL_SANITIZE=ON
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS)
	# The random API sequences and the huge/NaN-coordinate scenes against
	# the sanitized library (the clients get the ASan runtime preloaded).
	tests/ref/run_sanitized.sh $(ASAN_BUILD)/lib $(BUILD) --gtest_filter='*Fuzz*:*clip_huge*:*clip_near*'

# Speed against Mesa llvmpipe and softpipe (bench/run.sh; not a test).
bench:
	tools/setup-deps.sh bench
	$(CONFIGURE)
	cmake --build $(BUILD) -j $(JOBS)
	bench/run.sh $(BUILD)

# Libraries, headers, pkg-config and CMake package files, softgl-run.
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# A .deb that installs beside Mesa (under /opt/softgl; docs/INSTALL.md).
package: build
	cd $(BUILD) && cpack -G DEB

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) out
