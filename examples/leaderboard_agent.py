"""A leaderboard-shaped agent in 30 lines, evaluated on two town05 routes:
    .venv/bin/python examples/leaderboard_agent.py [OUT]
It steers at the route planner's target point, holds 6 m/s, and brakes for anything
the LiDAR sees in the lane just ahead (it runs red lights: it has no camera)."""
import math
import sys

import tat_sumo


class PursuitAgent:
    def setup(self, path_to_conf_file):
        self.cruise = 6.0  # m/s

    def sensors(self):
        return [{"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 1.3, "y": 0.0, "z": 2.5},
                {"type": "sensor.speedometer", "id": "speed"}]

    def run_step(self, input_data, timestamp):
        x, y = input_data["tat_sumo"][1]["target_point"]  # ego frame, y to the right (CARLA)
        speed = input_data["speed"][1]["speed"]
        bev = input_data["lidar"][1]  # (2, 256, 256), 8 px/m: row 0 is 32 m ahead
        blocked = bev[1, 192:244, 118:138].any()  # obstacles 1.5-8 m ahead, +-1.2 m
        steer = max(-1.0, min(1.0, 1.5 * math.atan2(y, x)))  # positive right, as CARLA
        throttle = 0.0 if blocked else max(0.0, min(0.75, 0.3 * (self.cruise - speed)))
        return tat_sumo.VehicleControl(steer=steer, throttle=throttle,
                                       brake=1.0 if blocked or speed > self.cruise + 1 else 0.0)


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "out/example-agent"
    results = tat_sumo.evaluate(PursuitAgent, routes="routes/town05_short.xml",
                                route_ids=["0", "1"], out=out, force=True)
    g = results["_checkpoint"]["global_record"]["scores"]
    print(f"DS {g['score_composed']:.2f}  RC {g['score_route']:.2f}  IS {g['score_penalty']:.3f}")
