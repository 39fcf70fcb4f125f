"""Parquet output: the schema of a study's rows, the part files of OUT/parts, written
atomically, and reading them back (resume, results)."""

import datetime
import os
import uuid

from .cases import Model, recorded_maxima
from .study import SPEED_KMH, Study

PARTS = "parts"


def schema(study: Study, model: Model, cases):
    """One Arrow schema for every part of a study."""
    import pyarrow as pa

    fields = [("case_id", pa.string()), ("case_index", pa.int64()), ("study", pa.string()), ("status", pa.string()),
              ("message", pa.string()), ("failed_at", pa.float64()), ("seconds", pa.float64()),
              ("contact_time", pa.float64()), ("contact_mass", pa.int64()), ("contact_position", pa.float64()),
              ("contact_gap", pa.float64()),
              ("worker", pa.string()), ("finished", pa.string()), ("fmu_guid", pa.string()),
              ("fmu_version", pa.string()), ("fmu_sha256", pa.string()), ("label", pa.string()),
              ("record", pa.string()), ("record_file", pa.string()), ("record_sha256", pa.string()),
              ("scale", pa.float64()), ("record_pga_g", pa.float64()), ("seed", pa.int64()),
              (SPEED_KMH, pa.float64()), ("start", pa.float64()), ("stop", pa.float64()), ("step", pa.float64()),
              ("parameters", pa.string()), ("vehicle.nominalGap", pa.float64()), ("control.gapBand", pa.float64())]
    names = {n for n, _ in fields}
    swept = []
    for c in cases:
        for n in c.parameters:
            if n not in names and n not in swept:
                swept.append(n)
    fields += [(n, model.arrow_type(n)) for n in sorted(swept)]
    fields += [(n, model.arrow_type(n)) for n in recorded_maxima(study, model)]
    if study.histories:
        fields += [(f"history.{n}", pa.list_(pa.float64())) for n in ["time"] + study.histories]
    fields += [("gap_band_exceeded", pa.bool_()), ("ride_limit_exceeded", pa.bool_())]
    return pa.schema(fields)


def part_files(out):
    folder = os.path.join(out, PARTS)
    if not os.path.isdir(folder):
        return []
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".parquet"))


def dataset(out):
    """The part files of OUT/parts as one pyarrow dataset (their schemas unified), or None."""
    import pyarrow as pa
    import pyarrow.dataset as ds
    import pyarrow.parquet as pq

    files = part_files(out)
    if not files:
        return None
    schemas = [pq.read_schema(f) for f in files]
    return ds.dataset(files, format="parquet", schema=pa.unify_schemas(schemas, promote_options="permissive"))


def completed_ids(out, retry_failed=False):
    """Ids of the cases whose rows are in OUT/parts (whatever their status); with
    `retry_failed`, only those whose last row has status "ok" (the others run again)."""
    d = dataset(out)
    if d is None:
        return set()
    table = d.to_table(columns=["case_id", "status"])
    last = dict(zip(table.column("case_id").to_pylist(), table.column("status").to_pylist()))
    return {cid for cid, status in last.items() if status == "ok" or not retry_failed}


def read_results(out, columns=None):
    """The study's results as one pyarrow Table, one row per case (the last written if a case
    appears twice), in case order."""
    import pyarrow as pa

    d = dataset(out)
    if d is None:
        return None
    table = d.to_table()
    ids = table.column("case_id").to_pylist()
    last = {cid: i for i, cid in enumerate(ids)}
    if len(last) != len(ids):
        table = table.take(pa.array(sorted(last.values())))
    table = table.sort_by([("case_index", "ascending")]) if "case_index" in table.column_names else table
    if columns:
        table = table.select(columns)
    return table


class PartWriter:
    """Writes batches of rows as OUT/parts/part-<run>-<n>.parquet (tmp file, then rename)."""

    def __init__(self, out, schema_, metadata):
        self.folder = os.path.join(out, PARTS)
        os.makedirs(self.folder, exist_ok=True)
        self.schema = schema_.with_metadata({k: v.encode("utf-8") for k, v in metadata.items()})
        # Names sort in the order written (read_results keeps the last row of a case) and never clash.
        self.run = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%S%f") + "-" + uuid.uuid4().hex[:6]
        self.count = 0
        self.rows_written = 0

    def write(self, rows):
        import pyarrow as pa
        import pyarrow.parquet as pq

        if not rows:
            return None
        table = pa.Table.from_pylist(rows, schema=self.schema)
        name = f"part-{self.run}-{self.count:05d}.parquet"
        tmp = os.path.join(self.folder, f".{name}.tmp")
        pq.write_table(table, tmp, compression="zstd")
        os.replace(tmp, os.path.join(self.folder, name))
        self.count += 1
        self.rows_written += len(rows)
        return name
