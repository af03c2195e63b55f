#!/usr/bin/env bash
# The benchmark driver (fixpipe issue 10): runs every workload on fixpipe (default threads), on
# fixpipe with FIXPIPE_THREADS=1 (the thread scaling) and on Mesa (llvmpipe) in the same
# invocation, alternating the builds run by run (the order rotates every repetition), with warm-up
# (W1: one untimed run of each program; W2-W7: one untimed frame at the start of every run, see
# bench_workloads.c), and reports per workload the median, the spread
# ((max - min) / median), the throughput ratio fixpipe/llvmpipe (= Mesa's median time / fixpipe's)
# and the speed-up of fixpipe's default thread count over one thread,
# as a Markdown table (stdout and OUT/results.md) and JSON (OUT/results.json).
#
#   W1      the book's Figure 2.1 as a whole process: heightplot --figure 2.1 -o x.png, wall time
#           and peak RSS (/usr/bin/time -f %M, else not reported)
#   W2..W7  fixpipe-bench / fixpipe-bench-mesa (bench_workloads.c): seconds per frame, measured in
#           the process around the frames (context creation and set-up excluded)
#
# usage: run_bench.sh --bench FIXPIPE_BENCH --heightplot HEIGHTPLOT [--bench-mesa EXE]
#                     [--heightplot-mesa EXE] [--out DIR] [--reps N] [--frames N] [--smoke]
# --smoke: every workload once at a tiny size on fixpipe only; checks only that each run succeeds.
set -euo pipefail

bench="" heightplot="" bench_mesa="" heightplot_mesa="" out="bench-results" reps=5 frames=1 smoke=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bench) bench="$2"; shift 2 ;;
    --heightplot) heightplot="$2"; shift 2 ;;
    --bench-mesa) bench_mesa="$2"; shift 2 ;;
    --heightplot-mesa) heightplot_mesa="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --smoke) smoke=1; shift ;;
    *) echo "run_bench.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
if [[ -z "$bench" || -z "$heightplot" ]]; then
  echo "run_bench.sh: --bench and --heightplot are required" >&2
  exit 2
fi
mkdir -p "$out"
export GALLIUM_DRIVER=llvmpipe GALLIUM_OVERRIDE_CPU_CAPS=sse4.1

have_time=0
if [[ -x /usr/bin/time ]]; then have_time=1; fi

now() { date +%s.%N; }

# W8's data: a 2000x2000 float32 .npy DEM (sums of sines of falling amplitude, in metres over a
# 10 km square), written once per run by python3's standard library (no numpy needed).
dem_npy() { # dem_npy FILE N
  python3 - "$1" "$2" <<'PY'
import math, struct, sys
path, n = sys.argv[1], int(sys.argv[2])
header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d), }" % (n, n)
header += " " * (63 - (10 + len(header)) % 64) + "\n"
waves = [(2.0 ** k, 400.0 / 1.8 ** k, 1.3 * k) for k in range(1, 9)]
with open(path, "wb") as f:
    f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode())
    for j in range(n):
        y = j / n
        row = [sum(a * math.sin(w * (x / n) * 6.283 + p) * math.cos(w * y * 5.1 - p) for w, a, p in waves) + 1200.0
               for x in range(n)]
        f.write(struct.pack("<%df" % n, *row))
PY
}

# run_w1 EXE PNG [W8]: prints "seconds peak_rss_kib" (rss "null" without /usr/bin/time). W1 draws
# Figure 2.1; with W8, the DEM in $out/dem.npy.
run_w1() {
  local exe="$1" png="$2" extra=() t0 t1 rss="null"
  local args=(--figure 2.1)
  if [[ "${3:-}" == W8 ]]; then
    args=(--data "$out/dem.npy" --domain 0:10000:0:10000 --zscale 3 --shading gouraud --colormap viridis --size 1280x960)
  fi
  if [[ $smoke -eq 1 ]]; then extra=(--size 64x48); fi
  t0=$(now)
  if [[ $have_time -eq 1 ]]; then
    /usr/bin/time -f %M -o "$out/time.txt" "$exe" "${args[@]}" "${extra[@]}" -o "$png" >/dev/null
    t1=$(now)
    rss=$(tail -n 1 "$out/time.txt")
  else
    "$exe" "${args[@]}" "${extra[@]}" -o "$png" >/dev/null
    t1=$(now)
  fi
  [[ -s "$png" ]] || { echo "run_bench.sh: $exe wrote no PNG" >&2; return 1; }
  echo "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f", b - a }') $rss"
}

# run_gl EXE W: prints "seconds_per_frame checksum".
run_gl() {
  local exe="$1" w="$2" line
  if [[ $smoke -eq 1 ]]; then
    line=$("$exe" "$w" --small --frames 1 --warmup 0)
  else
    line=$("$exe" "$w" --frames "$frames" --warmup 1)
  fi
  echo "$line" | sed -E 's/.*"seconds_per_frame":([0-9.eE+-]+),"checksum":([0-9]+).*/\1 \2/'
}

if [[ $smoke -eq 1 ]]; then
  dem_npy "$out/dem.npy" 40
else
  dem_npy "$out/dem.npy" 2000
fi

if [[ $smoke -eq 1 ]]; then
  run_w1 "$heightplot" "$out/w1.png" >/dev/null
  echo "W1 ok"
  run_w1 "$heightplot" "$out/w8.png" W8 >/dev/null
  echo "W8 ok"
  for w in W2 W3 W4 W5 W6 W7; do
    run_gl "$bench" "$w" >/dev/null
    echo "$w ok"
  done
  exit 0
fi

# fixpipe1: fixpipe with FIXPIPE_THREADS=1, for the thread scaling (fixpipe runs with its default,
# one rasterizer thread per core).
impls=(fixpipe fixpipe1)
if [[ -n "$bench_mesa" && -n "$heightplot_mesa" ]]; then impls+=(mesa); fi

# stats "v1 v2 ...": prints "median min max spread_percent".
stats() {
  echo "$1" | tr ' ' '\n' | grep -v '^$' | sort -g | awk '
    { v[NR] = $1 }
    END {
      n = NR; med = (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
      printf "%.6f %.6f %.6f %.1f", med, v[1], v[n], (med > 0 ? 100 * (v[n] - v[1]) / med : 0)
    }'
}

declare -A samples rss_samples checks
desc_W1="Figure 2.1 to PNG, whole process (heightplot --figure 2.1, 640x480)"
desc_W2="256x256 lit Gouraud quads, immediate mode, 640x480"
desc_W3="1000x1000 lit smooth grid, glDrawElements, 1920x1080"
desc_W4="1000x1000 lit smooth grid, immediate mode, 1920x1080"
desc_W5="20 blended full-screen quads, 1920x1080"
desc_W6="200x200 lit grid, LINEAR_MIPMAP_LINEAR texture, 1920x1080"
desc_W7="20000 lines + 20000 1px points + 5000 4px points, 1920x1080"
desc_W8="heightplot of a 2000x2000 DEM (.npy), Gouraud, viridis, 1280x960, whole process"

run_one() { # run_one W IMPL
  local w="$1" impl="$2" r
  if [[ "$w" == W1 || "$w" == W8 ]]; then
    case "$impl" in
      fixpipe) r=$(run_w1 "$heightplot" "$out/$w-$impl.png" "$w") ;;
      fixpipe1) r=$(FIXPIPE_THREADS=1 run_w1 "$heightplot" "$out/$w-$impl.png" "$w") ;;
      *) r=$(run_w1 "$heightplot_mesa" "$out/$w-$impl.png" "$w") ;;
    esac
    samples[$w,$impl]+="${r%% *} "
    rss_samples[$w,$impl]+="${r##* } "
  else
    case "$impl" in
      fixpipe) r=$(run_gl "$bench" "$w") ;;
      fixpipe1) r=$(FIXPIPE_THREADS=1 run_gl "$bench" "$w") ;;
      *) r=$(run_gl "$bench_mesa" "$w") ;;
    esac
    samples[$w,$impl]+="${r%% *} "
    checks[$w,$impl]="${r##* }"
  fi
}

load_start=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
for w in W1 W2 W3 W4 W5 W6 W7 W8; do
  # W1 and W8 measure whole processes: one untimed run of each warms the page cache and the
  # dynamic loader. W2-W7 warm up inside each run instead (one untimed frame before the timed ones).
  if [[ "$w" == W1 || "$w" == W8 ]]; then
    echo "== $w: warm-up" >&2
    for impl in "${impls[@]}"; do
      run_one "$w" "$impl"
      samples[$w,$impl]=""
      rss_samples[$w,$impl]=""
    done
  fi
  for ((rep = 0; rep < reps; ++rep)); do
    # Rotate the order every repetition, so that no build always runs first.
    order=()
    for ((k = 0; k < ${#impls[@]}; ++k)); do order+=("${impls[$(((k + rep) % ${#impls[@]}))]}"); done
    for impl in "${order[@]}"; do run_one "$w" "$impl"; done
    echo "== $w: repetition $((rep + 1))/$reps done" >&2
  done
done

# The versions as the libraries report them (GL_VERSION, GL_RENDERER of the W5 context at a tiny size).
gl_info() { # gl_info EXE: prints "GL_VERSION / GL_RENDERER"
  "$1" W5 --small --frames 1 --warmup 0 |
    sed -E 's/.*"gl_version":"([^"]*)","gl_renderer":"([^"]*)".*/\1 \/ \2/'
}
fixpipe_version=$(gl_info "$bench")
mesa_version="not found"
if [[ ${#impls[@]} == 3 ]]; then mesa_version=$(gl_info "$bench_mesa"); fi
cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //' || echo unknown)
ncpu=$(grep -c '^processor' /proc/cpuinfo || echo 0)
when=$(date -u '+%Y-%m-%d %H:%M UTC')
load_end=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)

md="$out/results.md" json="$out/results.json"
{
  echo "Date: $when; CPU: $cpu ($ncpu logical CPUs); fixpipe: $fixpipe_version; Mesa: $mesa_version" \
       "(GALLIUM_DRIVER=llvmpipe, GALLIUM_OVERRIDE_CPU_CAPS=sse4.1); $reps alternating runs per build; W1 and W8 after 1 warm-up" \
       "run of each, W2-W7 $frames timed frame(s) per run after 1 warm-up frame." \
       "Load average (1/5/15 min) at start: $load_start, at end: $load_end."
  echo
  echo "| Workload | fixpipe median (ms) | fixpipe spread | llvmpipe median (ms) | llvmpipe spread | throughput fixpipe/llvmpipe | fixpipe 1 thread (ms) | speed-up $ncpu threads / 1 |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|"
} >"$md"
{
  echo "{"
  echo "  \"date\": \"$when\", \"cpu\": \"$cpu\", \"logical_cpus\": $ncpu, \"fixpipe_version\": \"$fixpipe_version\", \"mesa_version\": \"$mesa_version\","
  echo "  \"repetitions\": $reps, \"frames_per_run\": $frames,"
  echo "  \"loadavg_start\": \"$load_start\", \"loadavg_end\": \"$load_end\","
  echo "  \"workloads\": ["
} >"$json"

first=1
for w in W1 W2 W3 W4 W5 W6 W7 W8; do
  desc_var="desc_$w"
  read -r fmed fmin fmax fspread <<<"$(stats "${samples[$w,fixpipe]}")"
  read -r omed omin omax ospread <<<"$(stats "${samples[$w,fixpipe1]}")"
  scaling=$(awk -v f="$fmed" -v o="$omed" 'BEGIN { printf "%.2f", (f > 0 ? o / f : 0) }')
  mmed="" mspread="" ratio="" mmin="" mmax=""
  if [[ ${#impls[@]} == 3 ]]; then
    read -r mmed mmin mmax mspread <<<"$(stats "${samples[$w,mesa]}")"
    ratio=$(awk -v f="$fmed" -v m="$mmed" 'BEGIN { printf "%.2f", (f > 0 ? m / f : 0) }')
  fi
  label="$w ${!desc_var}"
  rss_json=""
  if [[ ( "$w" == W1 || "$w" == W8 ) && $have_time -eq 1 ]]; then
    frss=$(stats "${rss_samples[$w,fixpipe]}" | awk '{ printf "%d", $1 }')
    rss_json=", \"fixpipe_peak_rss_kib\": $frss"
    label="$label; peak RSS fixpipe $((frss / 1024)) MiB"
    if [[ ${#impls[@]} == 3 ]]; then
      mrss=$(stats "${rss_samples[$w,mesa]}" | awk '{ printf "%d", $1 }')
      rss_json="$rss_json, \"llvmpipe_peak_rss_kib\": $mrss"
      label="$label, llvmpipe $((mrss / 1024)) MiB"
    fi
  fi
  ms() { awk -v s="$1" 'BEGIN { printf "%.1f", s * 1000 }'; }
  fms=$(ms "$fmed") mms="n/a"
  if [[ -n "$mmed" ]]; then mms=$(ms "$mmed"); fi
  echo "| $label | $fms | ${fspread}% | $mms | ${mspread:+$mspread%} | ${ratio:-n/a} | $(ms "$omed") | $scaling |" >>"$md"
  [[ $first -eq 1 ]] || echo "    ," >>"$json"
  first=0
  {
    echo -n "    {\"id\": \"$w\", \"description\": \"${!desc_var}\","
    echo -n " \"fixpipe\": {\"median_s\": $fmed, \"min_s\": $fmin, \"max_s\": $fmax, \"spread_percent\": $fspread,"
    echo -n " \"samples_s\": [$(echo ${samples[$w,fixpipe]} | tr ' ' ',')]}"
    echo -n ", \"fixpipe_1_thread\": {\"median_s\": $omed, \"min_s\": $omin, \"max_s\": $omax, \"spread_percent\": $ospread,"
    echo -n " \"samples_s\": [$(echo ${samples[$w,fixpipe1]} | tr ' ' ',')]}, \"thread_speedup\": $scaling"
    if [[ -n "$mmed" ]]; then
      echo -n ", \"llvmpipe\": {\"median_s\": $mmed, \"min_s\": $mmin, \"max_s\": $mmax, \"spread_percent\": $mspread,"
      echo -n " \"samples_s\": [$(echo ${samples[$w,mesa]} | tr ' ' ',')]}"
      echo -n ", \"throughput_ratio_fixpipe_over_llvmpipe\": $ratio"
    fi
    if [[ "$w" != W1 && "$w" != W8 && -n "$mmed" ]]; then
      echo -n ", \"checksums\": {\"fixpipe\": ${checks[$w,fixpipe]}, \"llvmpipe\": ${checks[$w,mesa]}}"
    fi
    echo "$rss_json}"
  } >>"$json"
done
{
  echo "  ]"
  echo "}"
} >>"$json"
rm -f "$out/time.txt"
cat "$md"
echo
echo "(written $md and $json)"
