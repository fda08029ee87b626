#!/bin/sh
# The Python module is pip-installable from the checkout (issue 20 point 8): a copy of
# bindings_c/python (so that the build's files stay out of the source tree) installed with
# the installed setuptools and no index (offline) into a target folder, then imported from
# there (the library from $MAST_LIBRARY).
# usage: python_pip_install.sh PYTHON SOURCE_DIR
set -eu
py="$1"
src="$2"
rm -rf py_pip_src py_pip_target
cp -r "$src/bindings_c/python" py_pip_src
rm -rf py_pip_src/__pycache__
"$py" -m pip install --quiet --disable-pip-version-check --no-build-isolation --no-deps \
  --no-index --target py_pip_target ./py_pip_src
cd py_pip_target
"$py" -c '
import os, mast
assert os.path.dirname(os.path.abspath(mast.__file__)) == os.getcwd(), mast.__file__
assert mast.version() == "0.3.0", mast.version()
print("installed", mast.__file__, mast.version())
'
