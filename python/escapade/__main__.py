"""python -m escapade COMMAND: `reproduce` makes the paper's simulation figures."""
import sys


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: python -m escapade reproduce --out DIR [--quick] [--only FIGURE ...]\n\n"
              "commands:\n  reproduce   the paper's simulation figures as PNG and PDF, their data and report.md")
        return 0 if argv else 2
    if argv[0] == "reproduce":
        from .reproduce import main as reproduce
        return reproduce(argv[1:])
    print(f"python -m escapade: unknown command {argv[0]!r} (try --help)", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
