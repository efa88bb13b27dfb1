# The Python package wildos_octomap (src/wildos_octomap), installed by catkin_python_setup().
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["wildos_octomap"], package_dir={"": "src"}))
