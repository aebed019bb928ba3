"""Using a policy outside training: ONNX export (``export``) and its onnxruntime runner
(``runtime``), ``zoo robustness``, and the trained policies shipped with the package (``pretrained``)."""
