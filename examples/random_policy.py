"""A Gymnasium loop with a random policy on town05's first short route:
    .venv/bin/python examples/random_policy.py [STEPS]"""
import sys

import gymnasium

import tat_sumo  # noqa: F401  (registers tat_sumo/Route-v0)

steps = int(sys.argv[1]) if len(sys.argv) > 1 else 400
env = gymnasium.make("tat_sumo/Route-v0")  # town05, routes/town05_short.xml, route 0
obs, info = env.reset(seed=0)
episode_return = 0.0
for t in range(steps):
    action = env.action_space.sample()  # steer (positive left), throttle, brake
    obs, reward, terminated, truncated, info = env.step(action)
    episode_return += reward
    if terminated or truncated:
        print(f"episode ended at tick {t}: {info['status']}, return {episode_return:.3f}")
        obs, info = env.reset()
        episode_return = 0.0
print(f"{steps} steps: camera {obs['camera'].shape}, lidar {obs['lidar'].shape}, "
      f"RC {info['route_completion']:.1f} %, {len(info['infractions'])} infractions, "
      f"return {episode_return:.3f}")
env.close()
