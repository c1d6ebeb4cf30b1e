"""``python -m powergraph``: the ``powergraph`` command line."""

from powergraph.cli import main

if __name__ == "__main__":  # pragma: no cover
    main(prog_name="powergraph")
