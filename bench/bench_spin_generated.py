#!/usr/bin/env python3
"""bench_spin_generated.py MODELS [COUNT] [FIRST_SEED]: `spin -a` on the Promela
model of COUNT (default 1000) generated playbooks, the round-trip generator's
(MODELS is build/dev/tests/verify/setplay_promela_models). Not in CI (CI checks
200 in verify/models): prints how many were accepted and why any was refused.
"""
import pathlib
import subprocess
import sys
import tempfile
import time


def main():
    models = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    first = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    start = time.monotonic()
    refused = []
    with tempfile.TemporaryDirectory() as work:
        work = pathlib.Path(work)
        gen = work / "gen"
        gen.mkdir()
        subprocess.run([models, str(gen), str(first), str(count)], check=True)
        files = sorted(gen.glob("*.pml"))
        for model in files:
            for loss in ("0", "1", "2", "3"):
                r = subprocess.run(["spin", f"-DLOSS={loss}", "-a", str(model)], cwd=work, capture_output=True, text=True)
                pan = work / "pan.c"
                if r.returncode != 0 or not pan.exists():
                    refused.append((model.name, loss, (r.stdout + r.stderr).strip()[-500:]))
                    break
                pan.unlink()
    print(f"{count} playbooks (seeds {first}..{first + count - 1}), {len(files)} models, "
          f"{len(files) - len(refused)} accepted by spin -a under LOSS 0-3, {len(refused)} refused, "
          f"{time.monotonic() - start:.0f} s")
    for name, loss, why in refused:
        print(f"  {name} LOSS={loss}: {why}")
    return 1 if refused else 0


if __name__ == "__main__":
    sys.exit(main())
