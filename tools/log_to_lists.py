#!/usr/bin/env python3
"""Example: load a hypark log into plain Python lists and print them.

    /usr/bin/python3 tools/log_to_lists.py out/reverse-in.log
"""
import json
import sys

from hypark_log import LogError, plans_as_lists, read_log


def main(argv):
    if len(argv) != 2:
        print("usage: log_to_lists.py LOG", file=sys.stderr)
        return 1
    try:
        log = read_log(argv[1])
    except (OSError, LogError) as e:
        print("log_to_lists.py: %s" % e, file=sys.stderr)
        return 1
    if log.truncated_tail:
        print("warning: " + log.warning, file=sys.stderr)
    header = log.records[0].header
    print(json.dumps({"format_version": header.format_version, "hypark": header.hypark_version,
                      "plans": plans_as_lists(log)}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
