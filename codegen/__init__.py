"""Code generation and the command line of the toolchain (``marine-ph``), imported as ``marine_ph.codegen``.

codegen turns the expressions of :mod:`marine_ph.derivations` into files: the identity
reports, the figures, and the generated code of every backend (``codegen/backends/``),
rendered through the Jinja2 templates of ``templates/``.
"""
