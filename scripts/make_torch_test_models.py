#!/usr/bin/python3
"""Writes TorchScript models scripted by Python's torch for siren_field's interop tests.

Usage: /usr/bin/python3 scripts/make_torch_test_models.py OUTPUT_DIR

Writes into OUTPUT_DIR:
  siren.pt          a SIREN MLP following siren_field's convention (recognised by the fused path),
                    output [N, 1]
  generic.pt        a non-SIREN network (softplus MLP plus a sphere distance), output [N]
  wrong_output.pt   maps [N, 3] to [N, 2]
  wrong_input.pt    expects [N, 2] inputs
  siren_values.txt, generic_values.txt
                    one probe point per line: x y z value dvalue/dx dvalue/dy dvalue/dz,
                    computed here by torch (float32 forward, autograd gradient)
Debian's python3-torch imports only under /usr/bin/python3.
"""
import os
import sys

import torch


class Siren(torch.nn.Module):
    def __init__(self, hidden_layers, width, omega0_first, omega0, lo, hi):
        super().__init__()
        self.omega0_first = float(omega0_first)
        self.omega0 = float(omega0)
        self.register_buffer("input_offset", (lo + hi) / 2)
        self.register_buffer("input_scale", 2.0 / (hi - lo))
        self.register_buffer("bounds_min", lo.double())
        self.register_buffer("bounds_max", hi.double())
        self.first = torch.nn.Linear(3, width)
        self.hidden = torch.nn.ModuleList([torch.nn.Linear(width, width) for _ in range(hidden_layers - 1)])
        self.out = torch.nn.Linear(width, 1)

    def forward(self, x):
        h = torch.sin(self.omega0_first * self.first((x - self.input_offset) * self.input_scale))
        for layer in self.hidden:
            h = torch.sin(self.omega0 * layer(h))
        return self.out(h)


class Generic(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.a = torch.nn.Linear(3, 16)
        self.b = torch.nn.Linear(16, 1)

    def forward(self, x):
        return torch.sqrt((x * x).sum(dim=1)) - 1.5 + 0.1 * self.b(torch.nn.functional.softplus(self.a(x))).squeeze(1)


class WrongOutput(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.a = torch.nn.Linear(3, 2)

    def forward(self, x):
        return self.a(x)


class WrongInput(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.a = torch.nn.Linear(2, 1)

    def forward(self, x):
        return self.a(x)


def write_values(module, points, path):
    x = points.clone().requires_grad_(True)
    f = module(x).reshape(-1)
    (g,) = torch.autograd.grad(f.sum(), x)
    with open(path, "w") as out:
        for p, v, d in zip(points.tolist(), f.tolist(), g.tolist()):
            out.write(" ".join(repr(float(c)) for c in p + [v] + d) + "\n")


def main():
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    torch.manual_seed(7)
    lo = torch.tensor([-4.0, -3.0, -1.0])
    hi = torch.tensor([6.0, 5.0, 3.0])
    siren = Siren(3, 32, 30.0, 20.0, lo, hi)
    with torch.no_grad():  # SIREN initialisation of the later layers
        for layer in list(siren.hidden) + [siren.out]:
            bound = (6.0 / layer.in_features) ** 0.5 / siren.omega0
            layer.weight.uniform_(-bound, bound)
        siren.first.weight.uniform_(-1.0 / 3, 1.0 / 3)
    points = lo + (hi - lo) * torch.rand(200, 3)
    modules = {
        "siren": siren,
        "generic": Generic(),
        "wrong_output": WrongOutput(),
        "wrong_input": WrongInput(),
    }
    for name, module in modules.items():
        scripted = torch.jit.script(module.eval())
        scripted.save(os.path.join(out_dir, name + ".pt"))
        if name in ("siren", "generic"):
            write_values(scripted, points, os.path.join(out_dir, name + "_values.txt"))


if __name__ == "__main__":
    main()
