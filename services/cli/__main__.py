"""``python -m services.cli``: the same as the ``fetch-robot`` command."""

from services.cli.main import main

if __name__ == "__main__":
    raise SystemExit(main())
