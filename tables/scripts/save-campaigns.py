#!/usr/bin/python3
"""Copy the background campaigns' run files into a checkout, so that a commit carries them.

    tables/scripts/save-campaigns.py SOURCE_TABLES DEST_TABLES

The project's machines are fresh every session: a campaign resumes in the next session only from
what main holds. For every campaign directory SOURCE_TABLES/NAME.runs/ this copies each run file
into DEST_TABLES/NAME.runs/:
  - a run the campaign has finished with (status `finished` and, in the campaign's own products
    NAME.h5, `accepted`, or its steps at the scene's `max_steps`) is copied without its
    /checkpoint group (the particle state, 0.9 MB at N = 1e4, that only a continuation reads);
  - any other run (running, stopped, finished but to be continued) is copied whole: it is the
    checkpoint the next session resumes from.
Files are written to a temporary name and renamed into place. `*.failed` markers are copied.
Needs h5py (Debian python3-h5py); a maintainer's tool, not part of the build or the tests.
"""
import os
import re
import shutil
import sys

import h5py


def max_steps_of(scene_file):
    """The campaign scene's max_steps (0 when absent): a plain `max_steps: N` line."""
    try:
        with open(scene_file, encoding="utf-8") as f:
            for line in f:
                m = re.match(r"^max_steps:\s*([0-9.eE+]+)", line)
                if m:
                    return int(float(m.group(1)))
    except OSError:
        pass
    return 0


def accepted_runs(products):
    """Run file stems that the products file NAME.h5 marks accepted (/runs_table/acceptance: one line
    per finished run, "<file> accepted" or "<file> <why not>"); empty if there is no such record."""
    out = set()
    if not os.path.exists(products):
        return out
    with h5py.File(products, "r") as f:
        if "runs_table/acceptance" not in f:
            return out
        for line in text(f["runs_table/acceptance"][()]).splitlines():
            parts = line.split()
            if len(parts) == 2 and parts[1] == "accepted":
                out.add(os.path.basename(parts[0])[: -len(".h5")] if parts[0].endswith(".h5") else os.path.basename(parts[0]))
    return out


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def copy_without_checkpoint(src, dst):
    with h5py.File(src, "r") as fin, h5py.File(dst, "w") as fout:
        for k, v in fin.attrs.items():
            fout.attrs[k] = v
        for name in fin:
            if name != "checkpoint":
                fin.copy(fin[name], fout, name=name)


def main(source, dest):
    saved = []
    for entry in sorted(os.listdir(source)):
        if not entry.endswith(".runs"):
            continue
        name = entry[: -len(".runs")]
        max_steps = max_steps_of(os.path.join(source, "scenes", name + ".yaml"))
        accepted = accepted_runs(os.path.join(source, name + ".h5"))
        out_dir = os.path.join(dest, entry)
        os.makedirs(out_dir, exist_ok=True)
        for run in sorted(os.listdir(os.path.join(source, entry))):
            src = os.path.join(source, entry, run)
            dst = os.path.join(out_dir, run)
            tmp = dst + ".tmp"
            kind = "whole"
            if run.endswith(".h5"):
                with h5py.File(src, "r") as f:
                    status = text(f["status"][()]) if "status" in f else ""
                    steps = 0
                    if "series/step" in f and f["series/step"].shape[0] > 0:
                        steps = int(f["series/step"][-1])
                stem = run[: -len(".h5")]
                final = status == "finished" and (stem in accepted or (max_steps > 0 and steps >= max_steps))
                if final:
                    copy_without_checkpoint(src, tmp)
                    kind = "final, without checkpoint"
                else:
                    shutil.copyfile(src, tmp)
                    kind = status or "no status"
            else:
                shutil.copyfile(src, tmp)
            os.replace(tmp, dst)
            saved.append((entry + "/" + run, kind, os.path.getsize(dst)))
    for path, kind, size in saved:
        print(f"{path}: {kind}, {size / 1e6:.2f} MB")
    print(f"{len(saved)} files, {sum(s for _, _, s in saved) / 1e6:.1f} MB")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
