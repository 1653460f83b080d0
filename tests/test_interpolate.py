"""The vectorised PCHIP of vpswim.table.interpolate against scipy's PchipInterpolator."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import PchipInterpolator

from vpswim.table.interpolate import local_pchip, pchip_coefficients, pchip_eval, pchip_slopes


def test_vectorised_pchip_matches_scipy():
    """The monotone-cubic helpers reproduce scipy's PchipInterpolator."""
    rng = np.random.default_rng(7)
    x = np.sort(rng.uniform(0, 5, 9))
    y = np.cumsum(rng.normal(size=(9, 3)), axis=0)  # three columns, non-monotone
    xq = rng.uniform(x[0], x[-1], 200)
    ref = PchipInterpolator(x, y, axis=0)(xq)  # (200, 3)
    c = pchip_coefficients(x, y, pchip_slopes(x, y))
    got = pchip_eval(x, c, np.repeat(xq[:, None], 3, axis=1))
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12)
    k = np.clip(np.searchsorted(x, xq, side="right") - 1, 0, x.size - 2)
    stencil = y[np.clip(k[:, None] + np.arange(-1, 3), 0, x.size - 1)]  # (200, 4, 3)
    np.testing.assert_allclose(local_pchip(x, k, stencil, xq), ref, rtol=1e-12, atol=1e-12)
