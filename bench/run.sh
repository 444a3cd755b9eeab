#!/usr/bin/env bash
# On-demand benchmarks (not part of the test suite). Builds Release into build-bench and prints tables.
#   bench/run.sh dem      our DEM (analytic JKR, a JKR table, the FE table) vs LAMMPS pair granular on the default
#                         4000-particle packing, 1 and 2 threads / MPI ranks, alternating runs (3 rounds)
#   bench/run.sh scaling  cost per particle-step at 4k, 16k, 32k, 64k, 256k particles (tiled packing), 1 and 2 threads,
#                         ours (FE table) beside LAMMPS (JKR, `replicate`d) on the same particles, ROUNDS rounds
#                         through every size; each size also relative to the same round's 4k run
#   bench/run.sh threads  the FE row per phase on 1 thread (core 0, core 1) and 2 threads, beside two independent
#                         1-thread runs at once (what the two cores give to work that shares nothing)
#   (dem and threads also print madem-core-latency before and after: a cache line's round trip between
#   the two CPUs and an empty 2-thread OpenMP region, the VM's period that two-thread figures depend on)
#   bench/run.sh lookup   ns per contact-table interpolation
#   bench/run.sh layout   GB/s one thread reads per-pair columns at in the pair loop's blocks of 128 slots, against
#                         the same bytes in order, in blocks of 16 and 8, and with the next block prefetched
#   bench/run.sh instructions  instructions per particle-step (valgrind), ours vs LAMMPS, 1 thread: a
#                         machine-independent figure where wall times are noisy (no memory stalls in it)
#   bench/run.sh profile  where the instructions go (callgrind, 1 thread, 40 − 10 steps): per particle-step for the
#                         normal law (table lookup), each friction law, the contact model, the loops around it,
#                         the neighbour list and the rest of the step, for the JKR and FE-table modes
#   bench/run.sh fe       fe_contact: the w = 7 w0 table family on 1 rank, on 2 ranks (radii over ranks) and on
#                         2 ranks sharing each radius' cells, and the time of each radius
# Environment: STEPS (default 2000), ROUNDS (3), BENCH_BUILD (build-bench), THREADS (scaling: 1 2).
set -euo pipefail
what=${1:-dem}
repo=$(cd "$(dirname "$0")/.." && pwd)
bdir=$(realpath -m "${BENCH_BUILD:-$repo/build-bench}")
steps=${STEPS:-2000}
rounds=${ROUNDS:-3}
if [ ! -e "$bdir/CMakeCache.txt" ]; then  # a new build tree: Release, the FE sub-build only for `fe`
  fe=OFF; [ "$what" = fe ] && fe=AUTO
  cmake -S "$repo" -B "$bdir" -DCMAKE_BUILD_TYPE=Release -DMADEM_BUILD_FE_CONTACT=$fe > /dev/null
fi
grep -q 'CMAKE_BUILD_TYPE:STRING=Release' "$bdir/CMakeCache.txt" || { echo "bench: $bdir is not a Release build" >&2; exit 1; }
cmake --build "$bdir" -j "$(nproc)" > "$bdir/build.log" 2>&1 || { tail -30 "$bdir/build.log"; exit 1; }
work="$bdir/bench_work"
mkdir -p "$work"
cd "$work"
w=$(awk 'BEGIN { printf "%.6g", 7 * 109.62 }')            # mJ/m², 7 w0
E=72.0 nu=0.17                                             # silica: the particles (and the JKR substrate)
packing="$repo/tables/default_packing_silica_w7_mu0.3.h5"

config() {  # name normal substrate-material table-pair-substrate [table]

  cat > "$1.yaml" <<YAML
version: 1
table: ${5:-$repo/tables/silica_fe_w7.h5}
particles: {density_kg_per_m3: 2200, youngs_modulus_GPa: $E, poisson_ratio: $nu}
substrate: $3
indenter: {name: diamond, youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}
contacts:
  particle_particle: {normal: $2, work_of_adhesion_mJ_per_m2: $w, sliding: mindlin, sliding_friction: 0.3, rolling: sds, rolling_friction: 0.05, rolling_stiffness_nN_per_nm: 20, twisting: marshall}
  particle_substrate: {normal: $2, $4work_of_adhesion_mJ_per_m2: $w, sliding: mindlin, sliding_friction: 0.3, rolling: sds, rolling_friction: 0.05, rolling_stiffness_nN_per_nm: 20, twisting: marshall}
  particle_indenter: {normal: $2, work_of_adhesion_mJ_per_m2: $w, sliding: mindlin, sliding_friction: 0.3, rolling: sds, rolling_friction: 0.05, rolling_stiffness_nN_per_nm: 20, twisting: marshall}
integration: {time_step_ps: 1.0, skin_nm: 0.5}
export: {packing: $packing, lammps_data: $work/packing.data}
YAML
}
# JKR: the LAMMPS setup (substrate of the particle material, as fix wall/gran assumes);
# jkr_table: the same physics through the tabulated law, a JKR table built here by madem-table
#   from bench/jkr_table.yaml (the pairs LAMMPS evaluates, no more);
# tabulated: the FE table with its own pairs (silicon substrate), the production configuration
#   (Sauer–Li: its van der Waals tail reaches 6–7.4 nm, ≈ 1.7× the pairs of JKR).
silica="{name: silica, youngs_modulus_GPa: $E, poisson_ratio: $nu}"
config jkr jkr "$silica" ""
"$bdir/shared/madem-table" write "$repo/bench/jkr_table.yaml" --overwrite -o "$work/jkr_table.h5" > /dev/null
config jkr_table tabulated "$silica" "" "$work/jkr_table.h5"
config tabulated tabulated "{name: silicon, youngs_modulus_GPa: 130.0, poisson_ratio: 0.28}" ""

# LAMMPS gets the same physics as ours, not the same material line: its 20220106 fix wall/gran
# takes the wall's modulus as E/(2(1−ν)) (43.4 GPa for silica, against E* = E/(2(1−ν²)) = 37.1
# GPa of a silica–silica contact, ours) and, for a NULL kt, a shear stiffness that is not 8G*.
# With E_in = 2E*, ν = 0 and an explicit kt = 8G* (G* = G/(2(2−ν)), G = E/(2(1+ν))) pair and
# wall both see E* and 8G*, as in our run. (Its JKR wall contact also only exists beyond δ ≈ 0.2
# nm of overlap, a known defect of that version: the wall's pull-off is not ours; the wall is a
# small share of the pairs.)
lammps_input() {
  local E_in kt
  E_in=$(awk -v E=$E -v nu=$nu 'BEGIN { printf "%.10g", 2 * E / (2 * (1 - nu * nu)) }')
  kt=$(awk -v E=$E -v nu=$nu 'BEGIN { G = E / (2 * (1 + nu)); printf "%.10g", 8 * G / (2 * (2 - nu)) }')
  local coeffs="jkr $E_in 0.0 0.0 $(awk -v w=$w 'BEGIN { printf "%.6g", 0.5 * w * 1e-3 }') damping viscoelastic tangential mindlin/force $kt 0.0 0.3 rolling sds 20.0 0.0 0.05 twisting marshall"
  cat > in.bench <<LMP
units nano
atom_style sphere
boundary p p f
comm_modify vel yes
read_data packing.data
pair_style granular
pair_coeff * * $coeffs
fix wall all wall/gran granular $coeffs zplane 0.0 NULL
fix integrate all nve/sphere
neighbor 0.5 bin
neigh_modify delay 0 every 1 check yes
timestep 0.001
thermo $steps
run 200
run $steps
LMP
}

# Both codes are bound to cores the same way (1 core: core 0; 2: cores 0 and 1) — mpirun binds
# ranks to cores by default, OpenMP threads are bound here: on a shared VM the two vCPUs can
# differ in speed, and an unbound single-thread run landed on either (bench/RESULTS.md).
ours() {  # config threads tile-x [tile-y]
  OMP_PLACES=cores OMP_PROC_BIND=close \
    "$bdir/bench/madem-bench" dem "$1.yaml" --steps "$steps" --threads "$2" --tile "${3:-1}" --tile-y "${4:-${3:-1}}"
}
lammps() {  # ranks [input]
  if ! command -v lmp > /dev/null; then echo "lmp: not installed (apt-get install lammps)" >&2; return 1; fi
  OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe --bind-to core -np "$1" lmp -in "${2:-in.bench}" -log none -screen lammps_$1.out > /dev/null
  # Loop time of the timed run (the second `run`), particle-steps per second
  awk -v s="$steps" '/^Loop time of/ {t=$4; n=$(NF-1)} END {printf "lammps: %d particles, %d steps, %s ranks, %.3f s, %.4g particle-steps/s\n", n, s, r, t, n * s / t}' r="$1" lammps_$1.out
}
rate() { sed -n 's/.* \([0-9.e+]*\) particle-steps\/s.*/\1/p'; }
latency() { "$bdir/bench/madem-core-latency" | sed "s/^/$1 /"; }  # the period a two-thread figure was taken in
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

case "$what" in
  dem)
    "$bdir/dem/madem-dem" export jkr.yaml --overwrite > /dev/null  # run.sh owns its work folder
    lammps_input
    : > runs.txt
    latency before > latency.txt
    for r in $(seq 1 "$rounds"); do   # alternating, so that machine noise hits every code alike
      for t in 1 2; do
        echo "jkr $t $(ours jkr $t | tee -a log.txt | rate)" >> runs.txt
        echo "jkr_table $t $(ours jkr_table $t | tee -a log.txt | rate)" >> runs.txt
        echo "tabulated $t $(ours tabulated $t | tee -a log.txt | rate)" >> runs.txt
        echo "lammps $t $(lammps $t | tee -a log.txt | rate)" >> runs.txt
      done
    done
    echo "| cores | madem JKR | madem JKR table | madem FE table | LAMMPS pair granular (JKR) | JKR / LAMMPS | JKR table / LAMMPS | FE table / LAMMPS |"
    echo "|---|---|---|---|---|---|---|---|"
    for t in 1 2; do
      j=$(awk -v t=$t '$1=="jkr" && $2==t {print $3}' runs.txt | median)
      k=$(awk -v t=$t '$1=="jkr_table" && $2==t {print $3}' runs.txt | median)
      b=$(awk -v t=$t '$1=="tabulated" && $2==t {print $3}' runs.txt | median)
      l=$(awk -v t=$t '$1=="lammps" && $2==t {print $3}' runs.txt | median)
      awk -v t=$t -v j=$j -v k=$k -v b=$b -v l=$l 'BEGIN { printf "| %d | %.3g | %.3g | %.3g | %.3g | %.2f | %.2f | %.2f |\n", t, j, k, b, l, j / l, k / l, b / l }'
    done
    echo "(particle-steps per second, median of $rounds alternating rounds of $steps steps; details: $work/log.txt)"
    latency after >> latency.txt
    cat latency.txt
    ;;
  scaling)
    # Ours (FE table) and LAMMPS (its JKR, as in `dem`) on the same tiled packing: LAMMPS tiles
    # the exported packing with `replicate`, the copies we tile (madem-bench --tile), so both
    # codes see the same particles. ROUNDS rounds, each going through every size and thread
    # count with both codes, so that a size's cost is also taken relative to the 4000-particle
    # run of the same round (the VM's periods move single figures by up to 2x; a ratio within a
    # round is what the flat-scaling line is judged on). THREADS: the thread counts (1 2).
    "$bdir/dem/madem-dem" export jkr.yaml --overwrite > /dev/null
    lammps_input
    sizes="1x1 2x2 4x2 4x4 8x8"  # copies in x × y of the 4000-particle packing
    for k in $sizes; do
      sed "s/^read_data packing.data\$/read_data packing.data\nreplicate ${k%x*} ${k#*x} 1/" in.bench > "in.scale_$k"
    done
    : > scaling.txt
    for r in $(seq 1 "$rounds"); do
      for k in $sizes; do
        for t in ${THREADS:-1 2}; do
          line=$(ours tabulated $t ${k%x*} ${k#*x})
          echo "$line" >> log.txt
          echo "$r $k $t ours $(echo "$line" | rate) $(echo "$line" | cut -d'|' -f2 | tr -s ' ' '_')" >> scaling.txt
          echo "$r $k $t lammps $(lammps $t "in.scale_$k" | tee -a log.txt | rate) -" >> scaling.txt
        done
      done
    done
    /usr/bin/python3 - scaling.txt "$rounds" "$steps" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
n_of = {"1x1": 4000, "2x2": 16000, "4x2": 32000, "4x4": 64000, "8x8": 256000}
cost, parts = {}, {}  # cost[(size, threads, code)][round]: µs per particle-step
for r, k, t, code, rate, br in rows:
    cost.setdefault((k, t, code), {})[r] = 1e6 / float(rate)
    if code == "ours": parts[(k, t)] = br.replace("_", " ").strip()  # (the last round's)
def rel(k, t, code):  # a size's cost over the same round's 4000-particle cost, median over rounds
    own, base = cost[(k, t, code)], cost[("1x1", t, code)]
    return statistics.median(own[r] / base[r] for r in own if r in base)
print("| particles | threads | ours, µs per particle-step | ours / ours at 4000 (same round) | LAMMPS, µs per particle-step | LAMMPS / LAMMPS at 4000 | LAMMPS / ours | our breakdown (last round) |")
print("|---|---|---|---|---|---|---|---|")
for t in sorted({t for _, _, t, *_ in rows}):
    for k in sorted({k for _, k, *_ in rows}, key=n_of.get):
        o, l = (statistics.median(cost[(k, t, code)].values()) for code in ("ours", "lammps"))
        print(f"| {n_of[k]} | {t} | {o:.3f} | {rel(k, t, 'ours'):.2f} | {l:.3f} | {rel(k, t, 'lammps'):.2f} | {l / o:.2f} | {parts[(k, t)]} |")
print(f"(medians of {sys.argv[2]} rounds of {sys.argv[3]} steps, every size and thread count with both codes in each round; details: log.txt, scaling.txt)")
PY
    ;;
  lookup)
    "$bdir/bench/madem-bench" lookup tabulated.yaml
    ;;
  layout)
    for f in 30 16 8; do taskset -c 0 "$bdir/bench/madem-layout-probe" "$rounds" $f; done  # fields read at once
    ;;
  threads)  # what two threads gain per phase, against what the two cores give to independent work
    # Alternating rounds of the FE row: 1 thread on core 0, 1 thread on core 1, two independent
    # 1-thread runs at once (one per core: the cores' own 2x, nothing shared), and 2 threads.
    one() { OMP_PLACES="{$1}" OMP_PROC_BIND=close "$bdir/bench/madem-bench" dem tabulated.yaml --steps "$steps" --threads 1; }
    : > threads.txt
    latency before > latency.txt
    for r in $(seq 1 "$rounds"); do
      echo "core0 $(one 0)" >> threads.txt
      echo "core1 $(one 1)" >> threads.txt
      one 0 > pair_a.txt & one 1 > pair_b.txt; wait
      echo "together0 $(cat pair_a.txt)" >> threads.txt
      echo "together1 $(cat pair_b.txt)" >> threads.txt
      echo "threads2 $(ours tabulated 2)" >> threads.txt
    done
    /usr/bin/python3 - threads.txt "$steps" <<'PY'
import re, statistics, sys
phases = ("neighbour", "pairs", "walls", "sums", "bookkeeping", "integrate")
runs = {}
for line in open(sys.argv[1]):
    tag, rest = line.split(" ", 1)
    total = float(re.search(r"([0-9.]+) s, ", rest).group(1))
    share = dict((k, float(v)) for k, v in re.findall(r"(" + "|".join(phases) + r") ([0-9.]+)%", rest))
    ms = {k: share[k] * total / 100.0 * 1000.0 / int(sys.argv[2]) for k in phases}
    ms["step"] = total * 1000.0 / int(sys.argv[2])
    runs.setdefault(tag, []).append(ms)
med = {tag: {k: statistics.median(r[k] for r in rs) for k in rs[0]} for tag, rs in runs.items()}
print("| phase (ms per step, median) | 1 thread, core 0 | 1 thread, core 1 | 2 threads | 2 threads / 1 |")
print("|---|---|---|---|---|")
for k in phases + ("step",):
    a, c, b = med["core0"][k], med["core1"][k], med["threads2"][k]
    print(f"| {k} | {a:.3f} | {c:.3f} | {b:.3f} | {a / b:.2f} |")
alone = statistics.median(r["step"] for r in runs["core0"] + runs["core1"])
both = statistics.median(r["step"] for r in runs["together0"] + runs["together1"])
print(f"\nTwo independent 1-thread runs at once: {both:.3f} ms per step each against {alone:.3f} alone, so the "
      f"two cores give {2 * alone / both:.2f}x to work that shares nothing; two threads give "
      f"{med['core0']['step'] / med['threads2']['step']:.2f}x. 2-thread step times of the rounds: "
      + ", ".join(f"{r['step']:.3f}" for r in runs["threads2"]) + " ms.")
PY
    latency after >> latency.txt
    cat latency.txt
    ;;
  lanes)  # one contact's step as a lane loop over structure-of-arrays contacts, per instruction set
    taskset -c 0 "$bdir/bench/madem-lane-ceiling"
    # and whether the engine's own lane kernels (dem/src/contact/pair_lanes.cpp) are vectorised in
    # every instruction-set variant: the compiler's report, with the build's own flags (the bits
    # would not change if they were not — tests/dem/test_pair_lanes.cpp — the speed would)
    flags="$bdir/dem/CMakeFiles/madem_dem.dir/flags.make"
    src="$repo/dem/src/contact/pair_lanes.cpp"
    # the file's own options (dem/CMakeLists.txt), as the build's compile line for it has them
    own=$(sed -n 's/.*\$(CXX_FLAGS) \(.*\) -MD -MT .*pair_lanes\.cpp\.o .*/\1/p' "$bdir/dem/CMakeFiles/madem_dem.dir/build.make")
    # shellcheck disable=SC2046,SC2086
    report=$(${CXX:-c++} $(sed -n 's/^CXX_INCLUDES = //p' "$flags") $(sed -n 's/^CXX_FLAGS = //p' "$flags") $own \
               -fopt-info-vec-optimized -c "$src" -o /dev/null 2>&1 |
             sed -n 's/.*pair_lanes\.cpp:\([0-9]*\):[0-9]*: optimized: loop vectorized using \([0-9]*\) byte vectors/\1 \2/p' | sort -u)
    echo "| engine lane loop (pair_lanes.cpp line) | vector widths (bytes) |"
    echo "|---|---|"
    missing=0
    for line in $(grep -n 'for (int s = 0; s < size; ++s)' "$src" | grep -v 'not a lane loop' | cut -d: -f1); do
      widths=$(echo "$report" | awk -v l="$line" '$1 == l {print $2}' | sort -n -u | tr '\n' ' ')
      echo "| $line | ${widths:-none} |"
      need="16 32 64"  # (a loop whose AVX-512 variant is written with intrinsics says so on its line)
      sed -n "${line}p" "$src" | grep -q '(AVX-512: ' && need="16 32"
      # (a loop whose baseline clone is scalar by design says so: the contact kernel's std::fma are
      # glibc calls on x86-64, which has no FMA instruction; the same bits, a slower fallback)
      sed -n "${line}p" "$src" | grep -q '(baseline: scalar' && need="32 64"
      for w in $need; do case " $widths" in *" $w "*) ;; *) missing=1 ;; esac; done
    done
    [ "$missing" = 0 ] || { echo "a lane loop is not vectorised for every instruction set (16, 32, 64 bytes)" >&2; exit 1; }
    # The report is per source line; a line of a template instantiated several times (the contact
    # kernel: SDS or Marshall rolling, with or without dashpots, a particle or a plane for body j)
    # counts as vectorised if one instantiation is. So each contact kernel variant of the built
    # object is checked too: its packed arithmetic on the registers of its set (xmm, ymm, zmm);
    # the AVX2 and AVX-512 variants must have some, the baseline's are listed (scalar by design,
    # above: its fused multiply-adds are calls).
    obj="$bdir/dem/CMakeFiles/madem_dem.dir/src/contact/pair_lanes.cpp.o"
    echo "| contact kernel variant | packed double operations on its set's registers |"
    echo "|---|---|"
    counts=$(objdump -d -C --no-show-raw-insn "$obj" | awk '
      /^[0-9a-f]+ <.*>:$/ { name = ""; if (match($0, /[a-z_]*(sds|marshall)_lanes_(baseline|avx2|avx512)\(/)) name = substr($0, RSTART, RLENGTH - 1); next }
      name == "" { next }
      { reg = name ~ /_avx512$/ ? "%zmm" : (name ~ /_avx2$/ ? "%ymm" : "%xmm") }
      /\t(v?(mul|add|sub|div|sqrt)pd) / && index($0, reg) { n[name]++ }
      { seen[name] = 1 }
      END { for (k in seen) print k, n[k] + 0 }' | sort)
    echo "$counts" | awk '{print "| " $1 " | " $2 " |"}'
    [ "$(echo "$counts" | wc -l)" = 24 ] && ! echo "$counts" | awk '$1 !~ /_baseline$/ && $2 == 0 {bad = 1} END {exit !bad}' ||
      { echo "a contact kernel variant is missing or not vectorised" >&2; exit 1; }
    ;;
  instructions)  # Ir of a 40-step run minus a 10-step run: setup cancels, 30 steps remain
    command -v valgrind > /dev/null || { echo "valgrind: not installed (apt-get install valgrind)" >&2; exit 1; }
    "$bdir/dem/madem-dem" export jkr.yaml --overwrite > /dev/null  # run.sh owns its work folder
    ir() { OMP_NUM_THREADS=1 valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null "$@" 2>&1 |
             sed -n 's/.*I *refs: *//p' | tr -d ,; }
    n=$(awk '/atoms/ {print $1; exit}' packing.data)
    echo "| code | instructions per particle-step | ratio to LAMMPS |"
    echo "|---|---|---|"
    lammps_input
    for s in 10 40; do { grep -v '^run ' in.bench; echo "run $s"; } > in.ir$s; done
    l=$(( $(ir lmp -in in.ir40 -log none -screen none) - $(ir lmp -in in.ir10 -log none -screen none) ))
    for c in jkr jkr_table tabulated; do
      o=$(( $(ir "$bdir/bench/madem-bench" dem $c.yaml --steps 40 --warmup 0 --threads 1) -
            $(ir "$bdir/bench/madem-bench" dem $c.yaml --steps 10 --warmup 0 --threads 1) ))
      awk -v c=$c -v o=$o -v l=$l -v n=$n 'BEGIN { printf "| madem %s | %.0f | %.2f |\n", c, o / 30 / n, o / l }'
    done
    awk -v l=$l -v n=$n 'BEGIN { printf "| LAMMPS pair granular | %.0f | 1 |\n", l / 30 / n }'
    ;;
  profile)  # inclusive instruction counts of the engine's parts, from callgrind's function totals
    command -v valgrind > /dev/null || { echo "valgrind: not installed (apt-get install valgrind)" >&2; exit 1; }
    "$bdir/dem/madem-dem" export jkr.yaml --overwrite > /dev/null  # run.sh owns its work folder
    n=$(awk '/atoms/ {print $1; exit}' packing.data)
    echo "| part (instructions per particle-step, inclusive) | madem jkr | madem JKR table | madem FE table |"
    echo "|---|---|---|---|"
    for c in jkr jkr_table tabulated; do  # 40 − 10 steps, so that what the setup calls (a first list build) cancels
      for s in 10 40; do
        OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file=profile_$c$s.out \
          "$bdir/bench/madem-bench" dem $c.yaml --steps $s --warmup 0 --threads 1 > /dev/null 2>&1
        callgrind_annotate --inclusive=yes --show-percs=no profile_$c$s.out > profile_$c$s.txt 2> /dev/null
      done
    done
    /usr/bin/python3 - "$n" <<'PY'
import re, sys
def totals(path):
    t = {}
    for line in open(path, errors="replace"):
        m = re.match(r"\s*([\d,]+)\s+[^:\s]*:(.*) \[(/[^\]]*)\]\s*$", line)  # count, file:function [object]
        if m:
            name = m.group(2)
            t[name] = t.get(name, 0) + int(m.group(1).replace(",", ""))
    return t
def part(t, *patterns):
    return sum(v for k, v in t.items() if any(re.search(p, k) for p in patterns))
n, steps = int(sys.argv[1]), 30
cols = []
for c in ("jkr", "jkr_table", "tabulated"):
    t40, t10 = totals(f"profile_{c}40.txt"), totals(f"profile_{c}10.txt")
    t = {k: v - t10.get(k, 0) for k, v in t40.items()}
    step = part(t, r"^madem::dem::Engine::step\(\)$")
    forces = part(t, r"^madem::dem::Engine::compute_forces\(\)$")
    model = part(t, r"^madem::dem::ContactModel::evaluate\(")
    normal = part(t, r"(TabulatedNormal|JKRNormal)::evaluate\(")
    sliding = part(t, r"MindlinSliding::apply\(")
    rolling = part(t, r"SDSRolling::apply\(")
    twisting = part(t, r"MarshallTwisting::apply\(")
    neighbour = part(t, r"NeighborList::needs_rebuild\(", r"Engine::rebuild_neighbors\(\)$")
    rows = [("whole step", step), ("normal law (incl. table lookup)", normal), ("sliding (mindlin)", sliding),
            ("rolling (sds)", rolling), ("twisting (marshall)", twisting),
            ("contact model, own work (kinematics, damping, bookkeeping)", model - normal - sliding - rolling - twisting),
            ("pair and wall loops, force sums, energy and event bookkeeping", forces - model),
            ("neighbour list rebuilds", neighbour),
            ("integration, rebuild criterion, rest of the step", step - forces - neighbour)]
    cols.append([(name, v / steps / n) for name, v in rows])
for row in zip(*cols):
    print(f"| {row[0][0]} | " + " | ".join(f"{v:.0f}" for _, v in row) + " |")
PY
    ;;
  fe)
    spec="$repo/tables/silica_fe_w7.yaml"
    # 1 rank; 2 ranks with the radii over the ranks; 2 ranks sharing each radius' cells
    for run in "1 1 fe_np1" "2 1 fe_np2" "2 2 fe_np2_split"; do
      set -- $run
      start=$(date +%s.%N)
      OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np $1 "$bdir/fe_contact/fe_contact" run "$spec" \
        -o $3.h5 -q --processes-per-radius $2
      end=$(date +%s.%N)
      awk -v a=$start -v b=$end -v np=$1 -v p=$2 'BEGIN { printf "fe_contact: table family %s on %d rank(s), %d per radius: %.0f s\n", "silica_fe_w7", np, p, b - a }'
    done
    # per radius: the wall time each table records in its convergence_info (radii over 2 ranks
    # run side by side, so that ratio shows what sharing the machine costs one radius; the
    # split run shows what two ranks on one radius gain)
    /usr/bin/python3 - fe_np1.h5 fe_np2.h5 fe_np2_split.h5 <<'PY'
import re, sys, h5py
def times(path):
    out = {}
    with h5py.File(path, "r") as f:
        for pair, g in f["pairs"].items():
            for name, r in g.items():
                if isinstance(r, h5py.Group) and name.startswith("radius_"):
                    info = r.attrs["convergence_info"]
                    info = info.decode() if isinstance(info, bytes) else info
                    dofs = int(re.search(r"(\d+) dofs", info).group(1))
                    sec = float(re.search(r"; ([0-9.e+-]+) s( on [0-9]+ MPI processes)?$", info).group(1))
                    out[(pair, float(r.attrs["radius_nm"]))] = (dofs, sec)
    return out
one, two, split = times(sys.argv[1]), times(sys.argv[2]), times(sys.argv[3])
print("| pair | R* [nm] | dofs | s (1 rank) | s (radii over 2 ranks) | ratio | s (2 ranks per radius) | ratio |")
print("|---|---|---|---|---|---|---|---|")
for key in sorted(one):
    (dofs, a), (_, b), (_, c) = one[key], two[key], split[key]
    print(f"| {key[0]} | {key[1]:.2f} | {dofs} | {a:.1f} | {b:.1f} | {b / a:.2f} | {c:.1f} | {c / a:.2f} |")
total = lambda t: sum(v[1] for v in t.values())
print(f"sum over radii: {total(one):.0f} s (1 rank), {total(two):.0f} s (radii over 2 ranks, side by side), "
      f"{total(split):.0f} s (2 ranks per radius)")
PY
    ;;
  *) echo "usage: bench/run.sh dem|scaling|threads|lookup|layout|lanes|instructions|profile|fe" >&2; exit 2 ;;
esac
