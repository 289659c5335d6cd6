import pytest


def pytest_collection_modifyitems(config, items):
    """Tests marked ``browser`` run only when asked for (``-m browser``): `make test` skips them."""
    if "browser" in (config.option.markexpr or ""):
        return
    skip = pytest.mark.skip(reason="needs Chromium and Xvfb (scripts/install-browser.sh): run with -m browser")
    for item in items:
        if item.get_closest_marker("browser"):
            item.add_marker(skip)
