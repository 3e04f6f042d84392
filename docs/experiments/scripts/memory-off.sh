#!/usr/bin/env bash
# What does a student's memory add? A student whose candidate head reads the MLP's output beside
# the LSTM's (dagger.skip), by default the shipped one, with the head's weights on the LSTM's
# output set to zero (columns 256-511 of ch_we; every other byte the same, " [diagnostic: memory
# off]" added to its name): a memoryless policy of the same MLP and head. Prints the two column
# blocks' norms, then flies every test suite, swept. Writes
# runs/experiments/memory-off/student-memory-off.pt and student-memory-off-run/.
# `memory-off.sh ARCHIVE NAME` does the same for another such student, writing
# runs/experiments/memory-off/NAME.pt and NAME-run/.
# Run from anywhere (ARCHIVE relative to the repository); uses build/bin/dodgebench (or
# $DODGEBENCH) and python3.
set -euo pipefail
{
cd "$(dirname "${BASH_SOURCE[0]}")/../../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
out=runs/experiments/memory-off
archive=${1:-assets/policies/student.pt}
name=${2:-student-memory-off}
mkdir -p "$out"
python3 - "$archive" "$out/$name.pt" <<'PY'
import io, json, math, pickle, struct, sys, zipfile
src, dst = sys.argv[1], sys.argv[2]

class Unpickler(pickle.Unpickler):
    """Reads a TorchScript archive's data.pkl: each tensor as (storage key, offset, size)."""
    def find_class(self, module, name):
        if module == "torch._utils" and name == "_rebuild_tensor_v2":
            return lambda storage, offset, size, stride, *rest: (storage, offset, tuple(size))
        if module == "torch" and name.endswith("Storage"):
            return name
        if module == "collections" and name == "OrderedDict":
            return dict
        if module.startswith("__torch__"):
            class Module:
                def __setstate__(self, state): self.state = state
            return Module
        return super().find_class(module, name)
    def persistent_load(self, pid):
        return pid[2]  # ('storage', type, key, location, numel)

with zipfile.ZipFile(src) as z:
    names = z.namelist()
    pkl = next(n for n in names if n.endswith("/data.pkl"))
    buffers = Unpickler(io.BytesIO(z.read(pkl))).load().state
    if "lstm_skip" not in buffers:
        sys.exit(src + ": not a student whose head reads the MLP's output beside the LSTM's")
    key, offset, (rows, cols) = buffers["ch_we"]
    lstm = buffers["w_hh"][2][1]
    mlp = cols - lstm
    data_name = pkl[: -len("data.pkl")] + "data/" + key
    w = list(struct.unpack("<%df" % (rows * cols), z.read(data_name)[4 * offset: 4 * (offset + rows * cols)]))
    norm = lambda a, b: math.sqrt(sum(w[r * cols + c] ** 2 for r in range(rows) for c in range(a, b)))
    print("ch_we [%d, %d]: norm of the MLP's columns %.4f, of the LSTM's %.4f" % (rows, cols, norm(0, mlp), norm(mlp, cols)))
    for r in range(rows):
        for c in range(mlp, cols):
            w[r * cols + c] = 0.0
    zeroed = struct.pack("<%df" % (rows * cols), *w)
    with zipfile.ZipFile(dst, "w", zipfile.ZIP_STORED) as o:
        for info in z.infolist():
            data = z.read(info.filename)
            if info.filename == data_name:
                data = data[: 4 * offset] + zeroed + data[4 * (offset + rows * cols):]
            elif info.filename.endswith("extra/dodgebench.json"):
                m = json.loads(data)
                m["name"] += " [diagnostic: memory off]"
                data = json.dumps(m).encode()
            o.writestr(info, data)
PY
suites=(dodgedrone-easy dodgedrone-medium dodgedrone-hard)
for e in warehouse street forest wasteland; do for l in easy medium hard; do suites+=("$e-$l"); done; done
args=()
for s in "${suites[@]}"; do args+=(--suite "$s"); done
rm -rf "$out/$name-run"
"$bin" run --policy "$out/$name.pt" "${args[@]}" --collision swept \
    --threads "${THREADS:-2}" --out "$out/$name-run" --quiet > /dev/null
exit
}
