"""The command line's commands, one module each (``pmpm-codegen <command>``; the registry is cli.py).

Each module has ``NAME``, ``add_parser(sub)`` (registers the command and its options on an argparse
subparsers object, through `common.command`) and ``run(args) -> int`` (the exit status; errors are raised
as errors.UserError and its kinds, which cli.main maps to statuses). A command checks and converts its
options and calls the domain (keywords, imported inside ``run``: the CLI starts without numpy or SymPy);
the domain modules do not know argparse.
"""
