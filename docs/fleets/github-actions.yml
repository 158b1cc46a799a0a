# A GitHub Actions workflow measuring litbench's sweep in 4 shards on GPU
# runners and merging them (docs/fleets.md). Copy to .github/workflows/.
# tests/fleet_test.cpp checks that the matrix covers every shard once and
# that the merge step names them all.
name: litbench-sweep
on: workflow_dispatch
jobs:
  shard:
    runs-on: [self-hosted, gpu]
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - run: bash -c 'source scripts/common.sh && install_missing $MAIN_PACKAGES'   # as root installs; else prints the apt line
      - run: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF && cmake --build build --target litbench -j
      - run: ./build/litbench run --shard ${{ matrix.shard }}/4 --seed 1 --no-chart --out results/shard-${{ matrix.shard }}
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: results/shard-${{ matrix.shard }}
  merge:
    needs: shard
    runs-on: [self-hosted, gpu]
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with:
          path: results
      - run: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF && cmake --build build --target litbench -j
      - run: ./build/litbench merge results/shard-1 results/shard-2 results/shard-3 results/shard-4 -o results/all
      - run: ./build/litbench chart results/all
      - run: ./build/litbench export --format bencher results/all -o results/all/bencher.json
      - uses: actions/upload-artifact@v4
        with:
          name: litbench-all
          path: results/all
