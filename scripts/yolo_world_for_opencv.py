#!/usr/bin/python3
"""Makes a YOLO-World ONNX export loadable by Debian's OpenCV 4.6 DNN.

YOLO-World's contrastive head scores every feature-map cell against the text
embeddings of its vocabulary with Einsum nodes ('bchw,bkc->bkhw'), which
OpenCV 4.6 cannot import. With a fixed vocabulary the embeddings are
constants (possibly behind Identity nodes), so each such Einsum is a 1x1
convolution whose kernels are the embeddings. Every other node is left as
it is.

usage: yolo_world_for_opencv.py INPUT.onnx OUTPUT.onnx
"""
import sys

import numpy
import onnx
from onnx import helper, numpy_helper

# The head's equation and the same with its operands swapped.
FEATURES_FIRST = "bchw,bkc->bkhw"
EMBEDDINGS_FIRST = "bkc,bchw->bkhw"


class RewriteError(Exception):
    pass


def constants(graph):
    """Values known without running the model: initializers, Constant nodes
    and Identity nodes of either (graph nodes are in topological order)."""
    known = {tensor.name: numpy_helper.to_array(tensor) for tensor in graph.initializer}
    for node in graph.node:
        if node.op_type == "Constant":
            for attribute in node.attribute:
                if attribute.name == "value":
                    known[node.output[0]] = numpy_helper.to_array(attribute.t)
        elif node.op_type == "Identity" and node.input[0] in known:
            known[node.output[0]] = known[node.input[0]]
    return known


def equation_of(node):
    for attribute in node.attribute:
        if attribute.name == "equation":
            return attribute.s.decode().replace(" ", "")
    raise RewriteError(f"Einsum node '{node.name}' has no equation")


def as_convolution(node, features, weights, initializers):
    """Einsum with constant embeddings (1, k, c): a 1x1 Conv with k kernels."""
    if weights.ndim != 3 or weights.shape[0] != 1:
        raise RewriteError(f"Einsum node '{node.name}': constant embeddings have shape {weights.shape}, expected (1, k, c)")
    stem = node.name or node.output[0]
    kernels = weights[0].reshape(weights.shape[1], weights.shape[2], 1, 1).astype(numpy.float32)
    initializers.append(numpy_helper.from_array(kernels, f"{stem}_kernels"))
    return helper.make_node("Conv", [features, f"{stem}_kernels"], list(node.output), name=f"{stem}_conv",
                            kernel_shape=[1, 1])


def without_unused(nodes, graph):
    """Drops nodes whose outputs nothing reads any more (the Identity that fed
    an embedding into a rewritten Einsum), last to first."""
    needed = {output.name for output in graph.output}
    kept = []
    for node in reversed(nodes):
        if any(name in needed for name in node.output):
            kept.append(node)
            needed.update(node.input)
    return list(reversed(kept))


def rewrite(model):
    graph = model.graph
    known = constants(graph)
    nodes, rewritten = [], 0
    for node in graph.node:
        if node.op_type != "Einsum":
            nodes.append(node)
            continue
        equation = equation_of(node)
        if equation == FEATURES_FIRST:
            features, embeddings = node.input
        elif equation == EMBEDDINGS_FIRST:
            embeddings, features = node.input
        else:
            raise RewriteError(f"Einsum node '{node.name}': equation '{equation}' is not the YOLO-World head's "
                               f"('{FEATURES_FIRST}')")
        if embeddings not in known:
            raise RewriteError(f"Einsum node '{node.name}': the text embeddings '{embeddings}' are not constant; "
                               "export with a fixed vocabulary")
        nodes.append(as_convolution(node, features, known[embeddings], graph.initializer))
        rewritten += 1
    del graph.node[:]
    graph.node.extend(without_unused(nodes, graph))
    onnx.checker.check_model(model)
    return rewritten


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    try:
        model = onnx.load(argv[1])
    except Exception as error:  # onnx raises several types for unreadable files
        print(f"{argv[1]}: cannot read the ONNX model: {error}", file=sys.stderr)
        return 1
    try:
        count = rewrite(model)
    except (RewriteError, onnx.checker.ValidationError) as error:
        print(f"{argv[1]}: {error}", file=sys.stderr)
        return 1
    onnx.save(model, argv[2])
    print(f"{argv[2]}: rewrote {count} Einsum node(s) for OpenCV DNN")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
