"""Export a PyTorch policy as a dodgebench-policy/1 archive and score it, all from Python.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/submit.py --out forward.pt

The policy here is a stand-in to replace with yours: a module that holds 2 m of height and flies
+x at 3 m/s from its position, velocity and attitude, ignoring obstacles. save_policy checks
the archive with the benchmark's own loader; evaluate scores it as `dodgebench run` would and
writes the run folder (the same files as the command: summary.csv, episodes.csv, latency.csv)."""

import argparse

import torch

import dodgebench

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--out", default="forward.pt")
parser.add_argument("--suite", default="dodgedrone-easy")
parser.add_argument("--run", default="runs/submit", help="the run folder to write")
args = parser.parse_args()

LAYOUT = [{"component": "position"}, {"component": "velocity", "frame": "world"},
          {"component": "rotation_matrix", "order": "column_major"}]


class Forward(torch.nn.Module):
    """obs (B, 15): position, world velocity, R_WB column-major -> (B, 4): collective thrust
    (m/s^2) and body rates (rad/s). A proportional controller: the wanted acceleration (3 m/s
    forward, 2 m up, the centre line), thrust along the body z axis, rates that turn that axis
    toward the wanted one (the example C plug-in's law)."""

    def forward(self, obs):
        p, v = obs[:, 0:3], obs[:, 3:6]
        body_x, body_y, body_z = obs[:, 6:9], obs[:, 9:12], obs[:, 12:15]
        a = torch.stack([1.5 * (3.0 - v[:, 0]),
                         2.0 * (0.0 - p[:, 1]) - 2.0 * v[:, 1],
                         3.0 * (2.0 - p[:, 2]) - 2.5 * v[:, 2] + 9.8066], dim=1)
        wanted = a / torch.linalg.norm(a, dim=1, keepdim=True)
        error = torch.cross(body_z, wanted, dim=1)  # world axes
        thrust = (a * body_z).sum(1, keepdim=True)
        rate_x = 8.0 * (body_x * error).sum(1, keepdim=True)
        rate_y = 8.0 * (body_y * error).sum(1, keepdim=True)
        return torch.cat([thrust, rate_x, rate_y, torch.zeros_like(thrust)], dim=1)


print(dodgebench.save_policy(Forward(), args.out, observation=LAYOUT, name="forward example"))
rows = dodgebench.evaluate(args.out, suites=[args.suite], out=args.run)
done = [r for r in rows if r["success"] == "1"]
print(f"{args.out} on {args.suite}: {len(done)} of {len(rows)} episodes reached the goal")
if done:
    mean = sum(float(r["time_to_finish_s"]) for r in done) / len(done)
    print(f"mean time to the goal {mean:.2f} s; the run folder is {args.run}")
