import numpy as np

import pendpaper as pp


def test_eq41_cart_double_pendulum():
    w = pp.natural_frequencies(pp.Chain.uniform(2, "cart"))
    assert np.allclose(w, [0.0, 3.527, 6.813], atol=5e-4)
