import pyimoabc


def test_version_is_the_crate_version():
    assert pyimoabc.__version__.count(".") == 2
