"""ExploRFM's Python side: the ExploRFM-Lite model and its training, export, calibration and
evaluation (the C++ nodelet only loads the TorchScript files these write). The executables
are thin scripts in scripts/ (./wildos train-model and eval-model call them)."""
