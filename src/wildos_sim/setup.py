# The Python package wildos_sim (src/wildos_sim), installed by catkin_python_setup().
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["wildos_sim"], package_dir={"": "src"}))
