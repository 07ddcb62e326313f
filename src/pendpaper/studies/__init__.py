"""Studies built on the modal solvers: parameter sweeps, veering, the continuum limit, forced response.

Each is a public namespace of the package: ``pp.sweep``, ``pp.veering``,
``pp.continuum`` and ``pp.response`` are these modules.
"""
