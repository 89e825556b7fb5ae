# shellcheck shell=bash
# The loads a timing run is made under, shared by rt-bench-series.sh and cyclictest-pair.sh
# (sourced, not run):
#   quiet   nothing added (whatever else the machine runs is said in the JSON: its load average)
#   cpu     stress-ng: one busy worker per CPU (matrix products) at normal priority
#   memory  stress-ng: one worker per CPU streaming through 256 MiB each (caches and memory bus)
# load_start LOAD starts it (its pid in LOAD_PID, empty for quiet) and lets it settle 2 s;
# load_stop ends it. load_tools installs cyclictest and stress-ng if missing (Debian, root).

load_tools() {
    command -v cyclictest >/dev/null || apt-get install -y -q rt-tests >/dev/null
    command -v stress-ng >/dev/null || apt-get install -y -q stress-ng >/dev/null
}

load_start() {
    local cpus
    cpus=$(nproc)
    LOAD_PID=""
    case "$1" in
        quiet) ;;
        cpu) stress-ng --cpu "$cpus" --cpu-method matrixprod --quiet & LOAD_PID=$! ;;
        memory) stress-ng --vm "$cpus" --vm-bytes 256M --vm-method read64 --quiet & LOAD_PID=$! ;;
        *) echo "unknown load $1 (quiet, cpu, memory)"; exit 2 ;;
    esac
    sleep 2
}

load_stop() {
    if [ -n "${LOAD_PID:-}" ]; then
        kill "$LOAD_PID"
        wait "$LOAD_PID" 2>/dev/null || true
    fi
    LOAD_PID=""
}
