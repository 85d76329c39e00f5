#!/usr/bin/python3
"""Writes a tiny model with YOLO-World's input/output layout for the tests.

Input `images` 1x3x640x640, output `output0` 1x(4+2)x8400 (80x80 + 40x40 +
20x20 cells). Each cell's feature vector is its mean red and green; the
head scores it against two constant "text embeddings" with an Einsum
('bchw,bkc->bkhw'), exactly the node OpenCV 4.6 cannot import, and a
sigmoid. Only the stride-32 cells respond; a cell scores high for
"red block" when it is red and for "green block" when it is green. Boxes
are the cells themselves (centre, 32 x 32). Also writes the class list.
With --computed-embeddings the embeddings pass through an Identity node, as
exports often leave them.

usage: make_tiny_yolo_world.py [--computed-embeddings] OUTPUT.onnx CLASSES.txt
"""
import sys

import numpy
import onnx
from onnx import TensorProto, helper, numpy_helper

SIZE = 640
STRIDES = (8, 16, 32)
CLASSES = ["red block", "green block"]
GAIN, THRESHOLD = 20.0, 0.8


def cell_boxes():
    boxes = []
    for stride in STRIDES:
        cells = SIZE // stride
        ys, xs = numpy.meshgrid(numpy.arange(cells), numpy.arange(cells), indexing="ij")
        centre_x = (xs.reshape(-1) + 0.5) * stride
        centre_y = (ys.reshape(-1) + 0.5) * stride
        side = numpy.full(centre_x.shape, 32.0)
        boxes.append(numpy.stack([centre_x, centre_y, side, side]))
    return numpy.concatenate(boxes, axis=1)[None].astype(numpy.float32)  # 1 x 4 x 8400


def build(computed_embeddings):
    nodes, initializers = [], []
    embeddings = numpy.array([[[1.0, 0.0], [0.0, 1.0]]], dtype=numpy.float32)  # 1 x k x c
    if computed_embeddings:
        initializers.append(numpy_helper.from_array(embeddings, "embedding_weights"))
        nodes.append(helper.make_node("Identity", ["embedding_weights"], ["text_embeddings"], name="embeddings"))
    else:
        initializers.append(numpy_helper.from_array(embeddings, "text_embeddings"))
    initializers.append(numpy_helper.from_array(cell_boxes(), "boxes"))
    initializers.append(numpy_helper.from_array(numpy.array([GAIN], dtype=numpy.float32), "gain"))
    initializers.append(numpy_helper.from_array(numpy.array([GAIN * THRESHOLD], dtype=numpy.float32), "offset"))
    scores = []
    for stride in STRIDES:
        active = 1.0 if stride == 32 else 0.0
        kernel = numpy.zeros((2, 3, stride, stride), dtype=numpy.float32)
        kernel[0, 0] = active / (stride * stride)  # feature 0: mean red
        kernel[1, 1] = active / (stride * stride)  # feature 1: mean green
        initializers.append(numpy_helper.from_array(kernel, f"cell_kernel_{stride}"))
        cells = SIZE // stride
        initializers.append(numpy_helper.from_array(numpy.array([1, 2, cells * cells], dtype=numpy.int64), f"flat_{stride}"))
        nodes += [
            helper.make_node("Conv", ["images", f"cell_kernel_{stride}"], [f"features_{stride}"],
                             kernel_shape=[stride, stride], strides=[stride, stride]),
            helper.make_node("Einsum", [f"features_{stride}", "text_embeddings"], [f"similarity_{stride}"],
                             name=f"contrastive_head_{stride}", equation="bchw,bkc->bkhw"),
            helper.make_node("Reshape", [f"similarity_{stride}", f"flat_{stride}"], [f"flat_similarity_{stride}"]),
        ]
        scores.append(f"flat_similarity_{stride}")
    nodes += [
        helper.make_node("Concat", scores, ["similarity"], axis=2),
        helper.make_node("Mul", ["similarity", "gain"], ["scaled"]),
        helper.make_node("Sub", ["scaled", "offset"], ["logits"]),
        helper.make_node("Sigmoid", ["logits"], ["class_scores"]),
        helper.make_node("Concat", ["boxes", "class_scores"], ["output0"], axis=1),
    ]
    graph = helper.make_graph(
        nodes, "tiny_yolo_world",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, SIZE, SIZE])],
        [helper.make_tensor_value_info("output0", TensorProto.FLOAT, [1, 4 + len(CLASSES), 8400])],
        initializers)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12)])
    model.ir_version = 7
    onnx.checker.check_model(model)
    return model


def main(argv):
    computed = "--computed-embeddings" in argv
    argv = [a for a in argv if a != "--computed-embeddings"]
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    onnx.save(build(computed), argv[1])
    with open(argv[2], "w") as classes:
        classes.write("\n".join(CLASSES) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
