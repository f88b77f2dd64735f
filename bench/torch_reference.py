#!/usr/bin/env python3
"""The geometry step of `aerial_lift bench train` in plain PyTorch on the CPU: the reference figure
the issue compares our trainer with (Debian's python3-torch; no tiny-cuda-nn, which needs CUDA).

Same configuration as DESIGN.md section 7 and `bench train`: hash grid L = 16 levels, F = 2 features,
T = 2^19 entries, resolutions 16 to 2048 along the box's longest side (the box's aspect ratio as in
our grid), density MLP 32 -> 64 -> 16, colour MLP (16 features + 16 spherical-harmonics values) ->
64 -> 64 -> 3, no biases, volume rendering of packed samples, MSE loss, Adam. The batch has the
shape of ours: RAYS rays of SAMPLES samples each, taken in a depth band around a surface under an
aerial camera, so that the table lookups have the locality of real rays.

Prints one JSON line: samples per second of forward + backward + Adam, and the split by phase.
Run as the README says: `env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python3 bench/torch_reference.py`.
"""
import argparse
import json
import math
import time

import torch

PRIMES = (1, 2654435761, 805459861)


class HashGrid(torch.nn.Module):
    def __init__(self, extent, levels=16, features=2, log2_table=19, coarsest=16, finest=2048):
        super().__init__()
        longest = max(extent)
        growth = math.exp((math.log(finest) - math.log(coarsest)) / (levels - 1))
        table = 2 ** log2_table
        self.levels = []
        for level in range(levels):
            along = coarsest * growth ** level
            resolution = [max(1, int(math.floor(along * e / longest))) for e in extent]
            dense = math.prod(r + 1 for r in resolution)
            hashed = dense > table
            size = table if hashed else dense
            self.levels.append((resolution, hashed, size))
        self.tables = torch.nn.ParameterList(
            torch.nn.Parameter(torch.empty(size, features).uniform_(-1e-4, 1e-4)) for _, _, size in self.levels)

    def forward(self, x):  # x: n x 3 in [0, 1]
        outputs = []
        for (resolution, hashed, size), table in zip(self.levels, self.tables):
            scale = torch.tensor(resolution, dtype=x.dtype)
            scaled = x.clamp(0, 1) * scale
            cell = torch.minimum(scaled.floor().long(), torch.tensor(resolution) - 1)
            frac = scaled - cell
            feature = 0
            for corner in range(8):
                offset = torch.tensor([(corner >> a) & 1 for a in range(3)])
                c = cell + offset
                if hashed:
                    index = (c[:, 0] * PRIMES[0]) ^ (c[:, 1] * PRIMES[1]) ^ (c[:, 2] * PRIMES[2])
                    index = index & (size - 1)
                else:
                    index = c[:, 0] + (resolution[0] + 1) * (c[:, 1] + (resolution[1] + 1) * c[:, 2])
                weight = torch.where(offset.bool(), frac, 1 - frac).prod(dim=1, keepdim=True)
                feature = feature + weight * table[index]
            outputs.append(feature)
        return torch.cat(outputs, dim=1)


def mlp(inputs, hidden, layers, outputs):
    modules, width = [], inputs
    for _ in range(layers):
        modules += [torch.nn.Linear(width, hidden, bias=False), torch.nn.ReLU()]
        width = hidden
    modules.append(torch.nn.Linear(width, outputs, bias=False))
    return torch.nn.Sequential(*modules)


def spherical_harmonics(d):  # degree 4: 16 values, as instant-ngp
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    xx, yy, zz = x * x, y * y, z * z
    return torch.stack([
        torch.full_like(x, 0.28209479177387814), -0.48860251190291987 * y, 0.48860251190291987 * z,
        -0.48860251190291987 * x, 1.0925484305920792 * x * y, -1.0925484305920792 * y * z,
        0.94617469575755997 * zz - 0.31539156525251999, -1.0925484305920792 * x * z,
        0.54627421529603959 * xx - 0.54627421529603959 * yy, 0.59004358992664352 * y * (-3.0 * xx + yy),
        2.8906114426405538 * x * y * z, 0.45704579946446572 * y * (1.0 - 5.0 * zz),
        0.3731763325901154 * z * (5.0 * zz - 3.0), 0.45704579946446572 * x * (1.0 - 5.0 * zz),
        1.4453057213202769 * z * (xx - yy), 0.59004358992664352 * x * (-xx + 3.0 * yy)], dim=1)


def batch(rays, samples, generator):
    """Rays from cameras 110 m over a 260 x 260 x 60 m box, samples in a 6 m band at the surface."""
    extent = torch.tensor([260.0, 260.0, 60.0])
    origin = torch.rand(rays, 3, generator=generator) * extent
    origin[:, 2] = extent[2] + 110.0
    direction = torch.randn(rays, 3, generator=generator) * torch.tensor([0.3, 0.3, 0.0])
    direction[:, 2] = -1.0
    direction = direction / direction.norm(dim=1, keepdim=True)
    surface_t = (origin[:, 2] - torch.rand(rays, generator=generator) * 20.0) / -direction[:, 2]
    band = torch.linspace(-3.0, 3.0, samples)
    t = surface_t[:, None] + band[None, :]
    positions = (origin[:, None, :] + t[..., None] * direction[:, None, :]) / extent
    delta = torch.full((rays, samples), 6.0 / samples)
    target = torch.rand(rays, 3, generator=generator)
    return (positions.reshape(-1, 3).clamp(0, 1), direction.repeat_interleave(samples, 0), delta.reshape(-1),
            target, extent.tolist())


def render(sigma, rgb, delta, rays, samples):
    alpha_log = -(sigma * delta).reshape(rays, samples)
    transmittance = torch.exp(torch.cumsum(alpha_log, dim=1) - alpha_log)  # exclusive
    weight = transmittance * (1 - torch.exp(alpha_log))
    return (weight[..., None] * rgb.reshape(rays, samples, 3)).sum(dim=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rays", type=int, default=2500)
    parser.add_argument("--samples", type=int, default=26, help="samples per ray (bench train's mean)")
    parser.add_argument("--iterations", type=int, default=6)
    parser.add_argument("--threads", type=int, default=2)
    arguments = parser.parse_args()
    torch.set_num_threads(arguments.threads)
    generator = torch.Generator().manual_seed(1)
    positions, directions, delta, target, extent = batch(arguments.rays, arguments.samples, generator)
    grid = HashGrid(extent)
    density = mlp(32, 64, 1, 16)
    colour = mlp(32, 64, 2, 3)
    optimiser = torch.optim.Adam(list(grid.parameters()) + list(density.parameters()) + list(colour.parameters()),
                                 lr=1e-2, betas=(0.9, 0.99), eps=1e-15)
    sh = spherical_harmonics(directions)
    seconds = {"forward": 0.0, "backward": 0.0, "optimiser": 0.0}
    for iteration in range(arguments.iterations + 1):  # the first is a warm-up, not timed
        start = time.perf_counter()
        features = density(grid(positions))
        sigma = torch.exp(features[:, 0].clamp(-15, 15))
        rgb = torch.sigmoid(colour(torch.cat([features, sh], dim=1)))
        loss = ((render(sigma, rgb, delta, arguments.rays, arguments.samples) - target) ** 2).mean()
        forward = time.perf_counter()
        optimiser.zero_grad()
        loss.backward()
        backward = time.perf_counter()
        optimiser.step()
        done = time.perf_counter()
        if iteration > 0:
            seconds["forward"] += forward - start
            seconds["backward"] += backward - forward
            seconds["optimiser"] += done - backward
    total = sum(seconds.values())
    samples = arguments.rays * arguments.samples * arguments.iterations
    print(json.dumps({"implementation": "pytorch " + torch.__version__, "threads": arguments.threads,
                      "samples_per_batch": arguments.rays * arguments.samples, "iterations": arguments.iterations,
                      "samples_per_second": samples / total,
                      "seconds_per_iteration": {k: v / arguments.iterations for k, v in seconds.items()}}))


if __name__ == "__main__":
    main()
