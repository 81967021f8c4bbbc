# Knockabout: build, play, test, bench. `make help` lists the targets.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help
.NOTPARALLEL:
MAKEFLAGS += --no-print-directory

# cargo/rustup from PATH, else from rustup's default home.
export PATH := $(PATH):$(HOME)/.cargo/bin
CARGO ?= cargo

WASM_BINDGEN := .tools/bin/wasm-bindgen
# The wasm build uses its own profile (Cargo.toml: small, LTO, one codegen unit).
WASM := target/wasm32-unknown-unknown/wasm/knockabout.wasm
PORT ?= 8000
# Bench runs as FIGHTERS:SECONDS of simulated time; override with e.g. make bench BENCH="100:10".
BENCH ?= 2:20 100:5 1000:1
# The peer bench (bench/peers): FIGHTERS:STEPS timed after 1 s of warm-up, in PEER_ROUNDS interleaved rounds.
PEERS ?= 2:2000 100:500 400:200 1000:100
PEER_ROUNDS ?= 5

# The suites `make test` runs, in this order (each is also a target of its own).
TEST_STEPS := lint test-native test-determinism test-js test-browser

.PHONY: help tools test-deps build build-native build-wasm dist play test $(TEST_STEPS) fuzz bless bench bench-peers bench-web report clean

help: ## List the targets
	@echo "usage: make TARGET   (variables: PORT=$(PORT), BENCH=\"$(BENCH)\")"
	@sed -n 's/^\([a-z-]*\):.*## \(.*\)/  \1\t\2/p' $(MAKEFILE_LIST) | expand -t 20

tools: ## Install the wasm32 target, rustfmt, clippy and wasm-bindgen-cli (pinned in Cargo.toml) into .tools/; no-op when present
	@bash scripts/tools.sh

test-deps: ## Install what the tests need when missing: chromium, Mesa's lavapipe (apt), playwright-core (npm ci)
	@bash scripts/test-deps.sh

build: build-native build-wasm ## Build the native runner and the wasm package (pkg/)

build-native: ## Build target/release/knockabout
	$(CARGO) build --release

# cdylib alone: with the rlib crate type beside it, cargo skips LTO.
build-wasm: tools ## Build the wasm library and run wasm-bindgen into pkg/
	$(CARGO) rustc --profile wasm --target wasm32-unknown-unknown --lib --crate-type cdylib
	$(WASM_BINDGEN) --target web --remove-name-section --remove-producers-section --out-dir pkg $(WASM)

dist: build-wasm ## Write dist/: the static site (HTML, JS, CSS, wasm and nothing else), for any static host
	bash scripts/dist.sh

play: build dist ## Build, then serve dist/ on http://127.0.0.1:PORT/
	python3 scripts/serve.py $(PORT) dist

test: build $(TEST_STEPS) ## Build, then run every test suite (TEST_STEPS)
	@echo "make test: all passed ($(TEST_STEPS))"

lint: tools ## The layering (scripts/layers.py), rustfmt --check, and clippy with warnings as errors (missing docs included), natively and for wasm32
	python3 scripts/layers.py
	$(CARGO) fmt --check
	$(CARGO) clippy --all-targets -- -D warnings
	$(CARGO) clippy --target wasm32-unknown-unknown --lib -- -D warnings

# The bounded fuzz run in make test does 3000 iterations; this one FUZZ_ITERS.
FUZZ_ITERS ?= 200000
fuzz: ## Fuzz the script parser and the share-link decoder longer (FUZZ_ITERS mutations, default 200000)
	KNOCKABOUT_FUZZ_ITERS=$(FUZZ_ITERS) $(CARGO) test --release --test script fuzzed -- --nocapture

test-native: test-deps ## Native cargo tests (the wgpu one on lavapipe)
	$(CARGO) test --release

test-determinism: build ## Native vs wasm reports and golden hashes over tests/scenarios/, and whole matches recorded natively replayed in wasm
	node tests/wasm/determinism.mjs

test-js: ## The page's own JS modules (node --test)
	node --test web/

test-browser: build dist test-deps ## The page (dist/, served under a sub-path) in headless Chromium: WebGPU, WebGL2 and CPU renderers, share links; figures and screenshots in out/browser/
	node tests/browser/run.mjs

bless: build-native ## Rewrite tests/golden/*.hash from the native runner (on purpose only)
	bash scripts/bless.sh

bench: build ## Native vs wasm (Node) step times for BENCH runs, with the ratio
	bash scripts/bench.sh $(BENCH)

bench-peers: ## Knockabout's step against Box2D v3 and rapier2d on one ragdoll crowd (PEERS, PEER_ROUNDS); writes docs/peers.md
	CARGO=$(CARGO) bash scripts/bench-peers.sh $(PEER_ROUNDS) $(PEERS)

bench-web: build dist test-deps ## Browser figures: page weight, time to first frame, per-frame simulation and drawing cost
	node tests/browser/run.mjs --figures

report: build-native ## Rewrite docs/behaviour.md from knockabout eval, robustness and matches --seeds 400 (about 2 min)
	bash scripts/report.sh

clean: ## Remove build outputs (target/, pkg/, out/); keeps .tools/
	$(CARGO) clean
	rm -rf pkg out
