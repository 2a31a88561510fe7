"""CLI verbs: one module per verb, each with ``configure(parser)`` and ``main(args)``."""
