"""A log record's prefix before a header line's message: the message is the line.

Scripts log their calibration and then append the data to the same file (Python's
logging with its default format 'INFO:thermal:spring constant = 1.37 pN/nm' or with a
time stamp '2026-12-24 10:00:00,123 INFO spring constant = ...', log4j's
'... INFO  [main] lab.Thermal - k = ...', Go's log package, syslog's 'Dec 24 10:00:00
host thermal[42]: ...', LabVIEW's 'stamp | INFO | ...').  What the record says is its
message; the time stamp, the level and the logger's name say only who said it when.
A prefix is a time stamp (a date with a time of day, or a time with seconds), a level
word in capitals, or both; a level alone must be followed by ':', ']' or '|', so a
sentence that starts with a capital word is no record.
"""

from __future__ import annotations

import re

from .rewrite import Prepared, split_lines

__all__ = ["log_message", "log_records"]

_LEVEL = (r"(?:TRACE|DEBUG|INFO|SUCCESS|NOTICE|WARNING|WARN|ERROR|CRITICAL|FATAL|SEVERE|"
          r"FINEST|FINER|FINE|CONFIG)")
# a date and a time of day (ISO 8601, Go's '2026/12/24', a zone or fraction after it),
# or a time with seconds alone; syslog's 'Dec 24 10:00:00'.  Each part is a fixed run
# of digits: a line of digits costs its length, never more
_TIME = r"\d{2}:\d{2}:\d{2}(?:[.,]\d{1,9})?(?:Z|[+-]\d{2}:?\d{2}| ?UTC)?"
_STAMP = re.compile(
    rf"\[?(?:\d{{4}}[-/.]\d{{2}}[-/.]\d{{2}}[T ]{_TIME}|{_TIME}"
    rf"|(?P<syslog>[A-Z][a-z]{{2}} [ \d]\d {_TIME}))\]?")
# after a syslog stamp: the host and the program's tag ('labpc thermal[4242]: ')
_SYSLOG_TAG = re.compile(r" +\S+ +[\w./-]+(?:\[\d+\])?: *")
_SEPARATORS = re.compile(r"[ \t|-]*")
_LEVEL_WORD = re.compile(rf"\[?{_LEVEL}\]?(?![\w.])")
# a level alone: 'INFO:', '[INFO]', 'INFO |' ('INFO' then a word is a sentence)
_LEVEL_ALONE = re.compile(rf"(?:\[{_LEVEL}\]|{_LEVEL}(?= *[|:]))")
# log4j's thread ('[main]') and a logger's name before ' - ' ('lab.Thermal - ')
_THREAD = re.compile(r"\[[^\]\n]{1,80}\] *")
# loguru's default '{name}:{function}:{line} - ' ('__main__:calibrate:42 - ', a
# function '<module>')
_DASH_LOGGER = re.compile(r"[\w.$]{1,120}(?::[\w.$<>]{1,120}:\d{1,9})? +- +")
# a bracket opened before the stamp closes after the logger's name (Rust's env_logger:
# '[2026-12-24T10:00:00Z INFO  thermal] message')
_BRACKET_LOGGER = re.compile(r"[^\]\s]{0,120}\] *")


def log_message(text: str) -> str | None:
    """The message of a log record's line, or None when the line is no log record.

    Parameters
    ----------
    text : str
        A header line without its comment mark.

    Returns
    -------
    str or None
        The text after the record's time stamp, level, thread and logger name (a
        logger written 'name:' before the message stays: it is the item's qualifier,
        as 'fit: k = 1.6 N/m'); None when the line starts with neither a time stamp
        nor a level.

    Examples
    --------
    >>> log_message("INFO:thermal:spring constant = 1.37 pN/nm")
    'thermal:spring constant = 1.37 pN/nm'
    >>> log_message("2026-12-24 10:00:00,123 - thermal - INFO - k = 0.1 N/m")
    'k = 0.1 N/m'
    >>> log_message("Dec 24 10:00:00 labpc thermal[4242]: T = 296 K")
    'T = 296 K'
    >>> log_message("2026-12-24 09:12:44.123 | INFO     | __main__:fit:88 - T = 296 K")
    'T = 296 K'
    >>> log_message("INFO text about the run") is None
    True
    """
    record = _record(text)
    return record[0] if record else None


def _record(text: str) -> tuple[str, bool] | None:
    """(message, whether a level or a syslog tag said it is a record), or None."""
    stamp = _STAMP.match(text)
    if stamp is None:
        level = _LEVEL_ALONE.match(text)
        if level is None:
            return None
        pos = _SEPARATORS.match(text, level.end()).end()
        return _after_logger(text, pos).lstrip(":"), True
    pos = stamp.end()
    if stamp.group("syslog"):
        tag = _SYSLOG_TAG.match(text, pos)
        return (text[tag.end():], True) if tag else (text[pos:].strip(), False)
    pos = _SEPARATORS.match(text, pos).end()
    for before_level in (_DASH_LOGGER, _THREAD):   # 'name - LEVEL', '[thread] LEVEL'
        found = before_level.match(text, pos)
        if found and _LEVEL_WORD.match(text, found.end()):
            pos = found.end()
    level = _LEVEL_WORD.match(text, pos)
    if level:
        pos = _SEPARATORS.match(text, level.end()).end()
    if text.startswith("[") and not stamp.group().endswith("]"):
        closing = _BRACKET_LOGGER.match(text, pos)
        pos = closing.end() if closing else pos
    return _after_logger(text, pos), level is not None


def _after_logger(text: str, pos: int) -> str:
    """The text from ``pos`` without a log4j thread and a 'logger - ' name."""
    pos = text.startswith(":", pos) + pos
    thread = _THREAD.match(text, pos)
    if thread:
        pos = thread.end()
    logger = _DASH_LOGGER.match(text, pos)
    if logger:
        pos = logger.end()
    return text[pos:].strip()


# a record's first character: a stamp's digit, a syslog month, '[' or a level's capital
_RECORD_START = frozenset("0123456789[ACDEFINSTWJMO")


def _is_record(line: str) -> str | None:
    """The message of a line a level (or a syslog tag) marks as a log record, when it
    says something in words; None for any other line (a data logger's row starts with
    a time stamp too, but no level follows it)."""
    if line[:1] not in _RECORD_START:
        return None
    record = _record(line)
    if record is None or not record[1] or not any(c.isalpha() for c in record[0]):
        return None
    return record[0]


def log_records(text: str, lines: list[str]) -> Prepared | None:
    r"""Rewrite the log records of a file as comment lines of their messages.

    A script that logs its settings and then appends its data leaves records above the
    rows whose time stamps and levels read as cells ('2026-12-24 10:00:00,124 INFO
    InvOLS = 45.1 nm/V' holds a date, a time and a number).  Each line that starts
    with a time stamp and a level, a level alone ('INFO:thermal:'), or a syslog stamp
    and tag becomes '# ' and its message, so that the message is a header line.

    Parameters
    ----------
    text : str
        The decoded file.
    lines : list of str
        Its first lines (:func:`afmid.io.rewrite.head_lines`); the file is scanned
        whole only when one of them is a record.

    Returns
    -------
    Prepared or None
        The text with each record's line rewritten (line numbers kept) and a warning
        naming them; None when no first line is a record.

    Examples
    --------
    >>> text = "2026-12-24 10:00:00,124 INFO InvOLS = 45.1 nm/V\nf psd\n1 2\n"
    >>> done = log_records(text, text.split("\n"))
    >>> done.text.split("\n")[0], done.warnings[0]
    ('# InvOLS = 45.1 nm/V', 'log records read as their messages: line 1')
    >>> log_records("2026-12-24 10:00:00 0.5 1.2\n", ["2026-12-24 10:00:00 0.5 1.2"]) is None
    True
    """
    if not any(_is_record(ln) for ln in lines):
        return None
    all_lines = split_lines(text)
    taken = []
    for i, line in enumerate(all_lines):
        message = _is_record(line)
        if message is not None:
            all_lines[i] = f"# {message}"
            taken.append(i)
    shown = ", ".join(str(i + 1) for i in taken[:6]) + (", ..." if len(taken) > 6 else "")
    return Prepared("\n".join(all_lines),
                    warnings=[f"log records read as their messages: line {shown}"])
