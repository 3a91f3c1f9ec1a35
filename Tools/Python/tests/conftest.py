# pytest setup of the acres module tests: the module from build/python (PYTHONPATH=build/python, as the README says,
# or found here), the terramechanics tool of the same build.
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BUILD = os.environ.get("ACRES_BUILD_DIR", os.path.join(ROOT, "build"))
if os.path.join(BUILD, "python") not in sys.path:
    sys.path.insert(0, os.path.join(BUILD, "python"))
