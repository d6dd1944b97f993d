"""Reads a Sortie campaign archive (HDF5) into plain numpy arrays and dicts.

Every section is optional: a failed or partial campaign may lack any of them, so each reader
returns None (or empty arrays) instead of raising when its group is absent.
Layout (agreed with campaign/): /provenance, /inputs, /campaign, /samples, /runs, /metrics,
/timeseries, optional /trim and /linear (see reports/README.md).
"""
import os

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")  # read while a campaign may still write

import h5py  # noqa: E402
import numpy as np  # noqa: E402

STATUS_NAMES = {0: "pending", 1: "ok", 2: "criterion failed", 3: "non-finite", 4: "error", 5: "timeout"}
FAILED = (2, 3, 4, 5)


def text(value):
    """An HDF5 attribute or string element as str."""
    if value is None:
        return ""
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray):
        if value.shape == ():
            return text(value[()])
        return ", ".join(text(v) for v in value.tolist())
    return str(value)


def strings(ds):
    """A 1-D string dataset as a list of str (fixed or variable length)."""
    if ds is None:
        return []
    raw = ds[()]
    if isinstance(raw, (bytes, str)):
        return [text(raw)]
    return [text(v) for v in np.asarray(raw).ravel().tolist()]


def matrix(ds, columns):
    """A 2-D float dataset; [runs x columns], tolerating an empty or 1-D one."""
    if ds is None:
        return np.zeros((0, columns))
    a = np.asarray(ds[()], dtype=float)
    if a.ndim == 1:
        a = a.reshape(-1, columns) if columns and a.size % max(columns, 1) == 0 else a.reshape(-1, 1)
    return a


class Archive:
    def __init__(self, path):
        self.path = path
        self.f = h5py.File(path, "r", locking=False)

    def close(self):
        self.f.close()

    def get(self, name):
        return self.f.get(name)

    def attrs(self, name):
        g = self.f.get(name)
        return {} if g is None else {k: text(v) for k, v in g.attrs.items()}

    def inputs(self):
        g = self.f.get("/inputs")
        rows = []
        if g is None:
            return rows
        for key in sorted(g.keys()):
            ds = g[key]
            body = strings(ds)
            size = sum(len(b.encode("utf-8")) for b in body)
            rows.append({"name": key, "path": text(ds.attrs.get("path", key)),
                         "role": text(ds.attrs.get("role", "")),
                         "sha256": text(ds.attrs.get("sha256", "")), "bytes": size})
        return rows

    def campaign_text(self):
        ds = self.f.get("/campaign/definition")
        if ds is None:
            g = self.f.get("/campaign")
            if isinstance(g, h5py.Dataset):
                ds = g
        return "\n".join(strings(ds)) if ds is not None else ""

    def table(self, group):
        """(values [runs x n], names, units, extra string columns) of /samples or /metrics."""
        names = strings(self.f.get(group + "/names"))
        units = strings(self.f.get(group + "/units"))
        units += [""] * (len(names) - len(units))
        values = matrix(self.f.get(group + "/values"), len(names))
        if values.shape[1] != len(names):
            names = names[: values.shape[1]] + [f"col{i}" for i in range(len(names), values.shape[1])]
            units = (units + [""] * values.shape[1])[: values.shape[1]]
        origins = strings(self.f.get(group + "/origins"))
        origins += [""] * (len(names) - len(origins))
        return values, names, units, origins

    def runs(self):
        """status, message, seed, wall_time arrays (length = number of runs known)."""
        status = self.f.get("/runs/status")
        status = np.asarray(status[()], dtype=int).ravel() if status is not None else np.zeros(0, int)
        n = status.size
        messages = strings(self.f.get("/runs/message"))
        messages += [""] * (n - len(messages))
        seed = self.f.get("/runs/seed")
        seed = np.asarray(seed[()]).ravel() if seed is not None else np.zeros(n, dtype=np.uint64)
        wall = self.f.get("/runs/wall_time")
        wall = np.asarray(wall[()], dtype=float).ravel() if wall is not None else np.full(n, np.nan)
        return status, messages[:n], seed, wall

    def channels(self):
        """Channel names, without the leading "time" the campaign writes for column 0."""
        names = strings(self.f.get("/timeseries/names"))
        if names and names[0].strip().lower() in ("time", "t", "simulation/sim-time-sec"):
            names = names[1:]
        return names

    def series(self):
        """{run index: [frames x (1+channels)]} for every run_NNNNNN dataset present."""
        g = self.f.get("/timeseries")
        out = {}
        if g is None:
            return out
        for key in g.keys():
            if not key.startswith("run_"):
                continue
            try:
                idx = int(key[4:])
            except ValueError:
                continue
            a = np.asarray(g[key][()], dtype=float)
            if a.ndim == 2 and a.shape[0] > 0:
                out[idx] = a
        return out
