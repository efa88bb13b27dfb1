# The Python package wildos_explorfm (src/wildos_explorfm), installed by catkin_python_setup().
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["wildos_explorfm"], package_dir={"": "src"}))
