"""Rows (the JSON of ``gallop study``, ``Case.study_row`` and any labels beside them) as
columns ready for ``pandas.DataFrame``."""

import math

import numpy as np


def columns(rows):
    """Rows (dicts) as a dict of columns, keys in order of first appearance: ``error`` and
    any column holding a string as a list (``""`` where a row has none), every other column
    as a float array with ``nan`` where a row has ``None`` or lacks the key."""
    keys = []
    for row in rows:
        for key in row:
            if key not in keys:
                keys.append(key)
    out = {}
    for key in keys:
        if key == "error" or any(isinstance(row.get(key), str) for row in rows):
            out[key] = ["" if row.get(key) is None else row[key] for row in rows]
        else:
            out[key] = np.array(
                [math.nan if row.get(key) is None else row[key] for row in rows],
                dtype=float,
            )
    return out
