# Thin wrapper over CMake: the two commands of the README.
BUILD ?= build
JOBS ?= 2

.PHONY: course test build clean

build:
	tools/setup-deps.sh build
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(BUILD) -j $(JOBS)

# The main job: render the course's examples to out/ (Part I listings on
# softgl's GL) and out/part2/ (the Part II raster algorithms).
course: build
	$(BUILD)/bin/softgl_course out
	mkdir -p out/part2
	$(BUILD)/bin/softgl_course_part2 out/part2

# Every test: unit, reference-vs-Mesa and client tests, then the unit
# tests again with softgl built under AddressSanitizer + UBSan.
ASAN_BUILD ?= build-asan
test:
	tools/setup-deps.sh test
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSOFTGL_WERROR=ON
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSOFTGL_SANITIZE=ON
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS)
	# The random API sequences and the huge/NaN-coordinate scenes against
	# the sanitized library (the clients get the ASan runtime preloaded).
	tests/ref/run_sanitized.sh $(ASAN_BUILD)/lib $(BUILD) --gtest_filter='*Fuzz*:*clip_huge*:*clip_near*'

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) out
