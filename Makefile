# SINC for Blender: short commands for the README.
#   make demo   - build, then generate a motion with the shipped default model (.npz/.bvh/.png/.blend)
#   make test   - build, then run every test tier (GoogleTest, pytest, tests inside Blender)
#   make test-blender4 - the in-Blender tests and the extension install on Blender 4.3 (CI runs it too)
#   make test-addon-bundle - the self-contained add-on zip installed where no LibTorch is (CI too)
PYTHON ?= /usr/bin/python3
BUILD ?= build
JOBS ?= 2
SHARED_DATA ?= $(abspath ../shared/data)
export SINC_DATA_CACHE ?= $(abspath $(BUILD)/data-cache)
OUT ?= out

.PHONY: deps build test test-native test-python test-blender test-blender4 test-addon-bundle demo data clean bench addon

deps:
	bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=$(PYTHON)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	@bash scripts/run-tests.sh $(BUILD) $(PYTHON)

test-native: build
	cd $(BUILD) && ctest --output-on-failure

test-python: build
	PYTHONPATH=python $(PYTHON) -m pytest -q tests/python

test-blender: build
	bash scripts/run-blender-tests.sh

# Blender 4.3 (Debian 13 root under build/blender4): in-Blender tests + extension install.
test-blender4: build
	bash scripts/test-blender4.sh

# The self-contained add-on zip (LibTorch and its libraries inside) in a clean Debian 12 root
# with Blender and no LibTorch/OpenBLAS: install, enable, generate.
test-addon-bundle: build
	bash scripts/test-addon-bundle.sh $(OUT)/sinc_blender-self-contained.zip

data: build
	PYTHONPATH=python $(PYTHON) -m sinc data build --shared $(SHARED_DATA)

demo: build
	bash scripts/demo.sh $(OUT)

clean:
	rm -rf $(BUILD)

# Installable Blender add-on zip (add-on + sinc package + native module + default model).
addon: build
	bash scripts/build-addon.sh $(OUT)/sinc_blender.zip
	bash scripts/test-addon-zip.sh $(OUT)/sinc_blender.zip
