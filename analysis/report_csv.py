"""The CSV reader the report pictures share (analysis/sweep_plots.py, analysis/voyage_picture.py).

A picture drawn from a malformed file is worse than none: every field is parsed by a small
parser that says what is wrong, and the reader names the file, the line and the column. The
BAM priority colours live here too, so that every picture paints an alert the same way.
"""
import csv
import math

# Alert priorities in rising order, in the bridge colours of IEC 62923 / IEC 62288 (caution
# yellow, warning orange, alarm red).
PRIORITIES = ("caution", "warning", "alarm")
PRIORITY_COLOURS = {"caution": "gold", "warning": "darkorange", "alarm": "red"}


class InputError(Exception):
    """A CSV that is missing or malformed; the message names the file and the problem."""


# Parsers of one field's text: each returns the value or raises ValueError saying what is wrong.
def choice(*allowed):
    def parse(text):
        if text not in allowed:
            raise ValueError(f"{text!r} is not one of {', '.join(allowed)}")
        return text
    return parse


def name(text):
    if not text:
        raise ValueError("is empty")
    return text


def count(text):
    try:
        value = int(text)
    except ValueError:
        raise ValueError(f"{text!r} is not a whole number") from None
    if value < 0:
        raise ValueError(f"{value} is negative")
    return value


def number(text):
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"{text!r} is not finite (an undefined value is an empty field)")
    return value


def fraction(text):
    value = number(text)
    if not 0 <= value <= 1:
        raise ValueError(f"{value} is outside 0..1")
    return value


def flag(text):
    if text not in ("0", "1"):
        raise ValueError(f"{text!r} is not 0 or 1")
    return text == "1"


def optional(parse):
    return lambda text: None if text == "" else parse(text)


def read_csv(path, columns):
    """The data rows of `path` as dicts of parsed values plus "line" (its line number).
    `columns`: column name -> parser; the header must name each (in any order)."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            try:
                header = next(reader, None)
                if header is None:
                    raise InputError(f"{path}: empty file, no header row")
                absent = [c for c in columns if c not in header]
                if absent:
                    raise InputError(f"{path}: the header lacks column(s) {', '.join(absent)} "
                                     f"(header: {','.join(header)})")
                rows = []
                for fields in reader:
                    if not fields:
                        continue  # a blank line
                    if len(fields) != len(header):
                        raise InputError(f"{path}: line {reader.line_num}: {len(fields)} fields, "
                                         f"the header has {len(header)}")
                    row = {"line": reader.line_num}
                    for column, parse in columns.items():
                        try:
                            row[column] = parse(fields[header.index(column)])
                        except ValueError as e:
                            raise InputError(f"{path}: line {reader.line_num}: "
                                             f"column {column}: {e}") from None
                    rows.append(row)
                return rows
            except csv.Error as e:
                raise InputError(f"{path}: line {reader.line_num}: {e}") from None
            except UnicodeDecodeError as e:
                raise InputError(f"{path}: not UTF-8 text: {e}") from None
    except FileNotFoundError:
        raise InputError(f"{path}: missing") from None
    except OSError as e:
        raise InputError(f"{path}: cannot be read: {e.strerror}") from None


def by_unique_key(path, rows, key_columns):
    """{key tuple: row}; a key that appears twice is refused."""
    out = {}
    for row in rows:
        key = tuple(row[c] for c in key_columns)
        if key in out:
            raise InputError(f"{path}: line {row['line']}: {'/'.join(map(str, key))} again "
                             f"(first on line {out[key]['line']})")
        out[key] = row
    return out
