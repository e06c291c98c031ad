# The field bridge's Python package (issue 12, docs/field.md), installed by catkin_python_setup().
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['swarm_coverage_field'], package_dir={'': 'python'}))
