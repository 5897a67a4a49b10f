"""Converts MediaPipe's BlazePose .tflite models to ONNX, for `mosculp track` (ONNX Runtime).

Usage: tflite_to_onnx.py MODEL.tflite OUT.onnx

No published converter handles these files: tflite2onnx 0.4.1 has no DENSIFY (the detector's
sparse weights) and stumbles on PAD, and tf2onnx needs all of TensorFlow. The models use a
dozen operators, so this script maps them one to one:

- Every tensor keeps TFLite's NHWC meaning. Operators that ONNX defines on NCHW (Conv,
  MaxPool, Resize, DepthToSpace) are wrapped in Transpose pairs, which ONNX Runtime's
  transpose optimiser cancels when the session is built.
- Constant sub-graphs (DEQUANTIZE of the float16 weights, DENSIFY of the sparse ones) are
  folded: their values are read from the reference interpreter (ai-edge-litert, every
  tensor preserved, no delegate), so the ONNX weights are exactly TFLite's float32 weights.
- SAME padding is made explicit from the static shapes (TensorFlow's rule: the odd pixel
  goes at the end).
"""

import sys

import numpy as np
import onnx
import tflite
from ai_edge_litert.interpreter import Interpreter, OpResolverType
from onnx import TensorProto, helper, numpy_helper

OP = tflite.BuiltinOperator
NAMES = {v: k for k, v in vars(OP).items() if not k.startswith("_")}
TO_NCHW = [0, 3, 1, 2]
TO_NHWC = [0, 2, 3, 1]


class Converter:
    def __init__(self, path):
        buf = open(path, "rb").read()
        self.model = tflite.Model.GetRootAsModel(buf, 0)
        self.graph = self.model.Subgraphs(0)
        self.nodes = []
        self.inits = {}
        self.count = 0
        # the reference run that gives every folded constant its float32 value
        self.interp = Interpreter(
            model_path=path,
            experimental_op_resolver_type=OpResolverType.BUILTIN_WITHOUT_DEFAULT_DELEGATES,
            experimental_preserve_all_tensors=True,
        )
        self.interp.allocate_tensors()
        for d in self.interp.get_input_details():
            self.interp.set_tensor(d["index"], np.zeros(d["shape"], np.float32))
        self.interp.invoke()
        self.constant = set()
        for i in range(self.graph.TensorsLength()):
            t = self.graph.Tensors(i)
            if self.model.Buffers(t.Buffer()).DataLength() > 0:
                self.constant.add(i)

    def name(self, i):
        return self.graph.Tensors(i).Name().decode()

    def shape(self, i):
        return [int(d) for d in self.graph.Tensors(i).ShapeAsNumpy()]

    def fresh(self, stem):
        self.count += 1
        return f"{stem}__{self.count}"

    def const_value(self, i):
        return np.array(self.interp.get_tensor(i))

    def use(self, i):
        """The ONNX name of tensor i; a constant becomes a float32 (or int) initializer."""
        n = self.name(i)
        if i in self.constant and n not in self.inits:
            v = self.const_value(i)
            if v.dtype == np.float16:
                v = v.astype(np.float32)
            self.inits[n] = numpy_helper.from_array(v, n)
        return n

    def init(self, stem, value):
        n = self.fresh(stem)
        self.inits[n] = numpy_helper.from_array(value, n)
        return n

    def node(self, op, inputs, outputs, **attrs):
        self.nodes.append(helper.make_node(op, inputs, outputs, name=self.fresh(op), **attrs))

    def activation(self, x, out, fused):
        A = tflite.ActivationFunctionType
        if fused == A.NONE:
            self.node("Identity", [x], [out])
        elif fused == A.RELU:
            self.node("Relu", [x], [out])
        elif fused == A.RELU6:
            lo, hi = self.init("lo", np.float32(0)), self.init("hi", np.float32(6))
            self.node("Clip", [x, lo, hi], [out])
        else:
            raise SystemExit(f"unsupported fused activation {fused}")

    def nchw(self, op, x, out, fused, inputs=(), **attrs):
        """op on NCHW between two transposes; then the fused activation, in NHWC."""
        t_in, t_out, y = self.fresh("nchw"), self.fresh("op"), self.fresh("nhwc")
        self.node("Transpose", [x], [t_in], perm=TO_NCHW)
        self.node(op, [t_in, *inputs], [t_out], **attrs)
        self.node("Transpose", [t_out], [y], perm=TO_NHWC)
        self.activation(y, out, fused)

    @staticmethod
    def same_pads(size, kernel, stride, dilation):
        begin, end = [], []
        for n, k, s, d in zip(size, kernel, stride, dilation):
            out = -(-n // s)
            total = max((out - 1) * s + (k - 1) * d + 1 - n, 0)
            begin.append(total // 2)
            end.append(total - total // 2)
        return begin + end

    def options(self, op, cls):
        o = cls()
        t = op.BuiltinOptions()
        o.Init(t.Bytes, t.Pos)
        return o

    def convert_op(self, op):
        code = self.model.OperatorCodes(op.OpcodeIndex())
        kind = max(code.BuiltinCode(), code.DeprecatedBuiltinCode())
        ins = [int(i) for i in op.InputsAsNumpy()]
        outs = [int(i) for i in op.OutputsAsNumpy()]
        if all(i in self.constant for i in ins if i >= 0):
            # a constant sub-graph (DEQUANTIZE, DENSIFY): folded to its TFLite value
            self.constant.update(outs)
            return
        out = self.name(outs[0])
        if kind in (OP.CONV_2D, OP.DEPTHWISE_CONV_2D):
            depthwise = kind == OP.DEPTHWISE_CONV_2D
            o = self.options(op, tflite.DepthwiseConv2DOptions if depthwise else tflite.Conv2DOptions)
            w = self.const_value(ins[1]).astype(np.float32)
            kh, kw = w.shape[1], w.shape[2]
            channels = self.shape(ins[0])[3]
            w = w.transpose(3, 0, 1, 2) if depthwise else w.transpose(0, 3, 1, 2)
            stride = [o.StrideH(), o.StrideW()]
            dil = [o.DilationHFactor(), o.DilationWFactor()]
            n, h, wd, c = self.shape(ins[0])
            pads = (self.same_pads([h, wd], [kh, kw], stride, dil)
                    if o.Padding() == tflite.Padding.SAME else [0, 0, 0, 0])
            inputs = [self.init("w", np.ascontiguousarray(w))]
            if len(ins) > 2 and ins[2] >= 0:
                inputs.append(self.use(ins[2]))
            self.nchw("Conv", self.use(ins[0]), out, o.FusedActivationFunction(), inputs,
                      kernel_shape=[kh, kw], strides=stride, dilations=dil, pads=pads,
                      group=channels if depthwise else 1)
        elif kind == OP.MAX_POOL_2D:
            o = self.options(op, tflite.Pool2DOptions)
            k = [o.FilterHeight(), o.FilterWidth()]
            stride = [o.StrideH(), o.StrideW()]
            n, h, wd, c = self.shape(ins[0])
            pads = (self.same_pads([h, wd], k, stride, [1, 1])
                    if o.Padding() == tflite.Padding.SAME else [0, 0, 0, 0])
            self.nchw("MaxPool", self.use(ins[0]), out, o.FusedActivationFunction(),
                      kernel_shape=k, strides=stride, pads=pads)
        elif kind == OP.ADD:
            o = self.options(op, tflite.AddOptions)
            s = self.fresh("sum")
            self.node("Add", [self.use(ins[0]), self.use(ins[1])], [s])
            self.activation(s, out, o.FusedActivationFunction())
        elif kind == OP.CONCATENATION:
            o = self.options(op, tflite.ConcatenationOptions)
            s = self.fresh("cat")
            self.node("Concat", [self.use(i) for i in ins], [s], axis=o.Axis())
            self.activation(s, out, o.FusedActivationFunction())
        elif kind == OP.RESHAPE:
            shape = np.array(self.shape(outs[0]), np.int64)
            self.node("Reshape", [self.use(ins[0]), self.init("shape", shape)], [out])
        elif kind == OP.PAD:
            p = self.const_value(ins[1]).astype(np.int64)
            pads = np.concatenate([p[:, 0], p[:, 1]])
            self.node("Pad", [self.use(ins[0]), self.init("pads", pads)], [out], mode="constant")
        elif kind == OP.LOGISTIC:
            self.node("Sigmoid", [self.use(ins[0])], [out])
        elif kind == OP.RESIZE_BILINEAR:
            o = self.options(op, tflite.ResizeBilinearOptions)
            if o.AlignCorners():
                mode = "align_corners"
            elif o.HalfPixelCenters():
                mode = "half_pixel"
            else:
                mode = "asymmetric"
            n, h, wd, c = self.shape(outs[0])
            sizes = self.init("sizes", np.array([n, c, h, wd], np.int64))
            self.nchw("Resize", self.use(ins[0]), out, tflite.ActivationFunctionType.NONE,
                      ["", "", sizes], mode="linear", coordinate_transformation_mode=mode)
        elif kind == OP.DEPTH_TO_SPACE:
            o = self.options(op, tflite.DepthToSpaceOptions)
            self.nchw("DepthToSpace", self.use(ins[0]), out, tflite.ActivationFunctionType.NONE,
                      blocksize=o.BlockSize(), mode="DCR")
        else:
            raise SystemExit(f"unsupported TFLite operator {NAMES.get(kind, kind)}")

    def convert(self):
        for k in range(self.graph.OperatorsLength()):
            self.convert_op(self.graph.Operators(k))

        def info(i):
            return helper.make_tensor_value_info(self.name(i), TensorProto.FLOAT, self.shape(i))

        graph = helper.make_graph(
            self.nodes,
            "blazepose",
            [info(int(i)) for i in self.graph.InputsAsNumpy()],
            [info(int(i)) for i in self.graph.OutputsAsNumpy()],
            list(self.inits.values()),
        )
        model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)],
                                  producer_name="mosculp reference/video/tflite_to_onnx.py")
        model.ir_version = 8
        onnx.checker.check_model(model)
        return model


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__.splitlines()[2])
    onnx.save(Converter(sys.argv[1]).convert(), sys.argv[2])


if __name__ == "__main__":
    main()
