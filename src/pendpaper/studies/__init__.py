"""Studies built on the modal solvers: parameter sweeps and sensitivities, veering, the continuum limit,
forced response, and the inverse problem of design.

Each is a public namespace of the package: ``pp.sweep``, ``pp.veering``, ``pp.continuum``,
``pp.response`` and ``pp.design`` are these modules.
"""
