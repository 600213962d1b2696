#!/usr/bin/env python3
"""Plays one qsoccer match through `serve`: random legal actions for the ten home
outfield players until the final whistle, then the score. Standard library only.

    python3 random_client.py [JAR] [MINUTES]     (defaults: target/qsoccer.jar, 10)
"""
import json
import random
import subprocess
import sys

jar = sys.argv[1] if len(sys.argv) > 1 else "target/qsoccer.jar"
minutes = float(sys.argv[2]) if len(sys.argv) > 2 else 10
server = subprocess.Popen(["java", "-jar", jar, "serve"], stdin=subprocess.PIPE,
                          stdout=subprocess.PIPE, text=True)


def ask(request):
    """Sends one request and returns the answer; stops on an error."""
    server.stdin.write(json.dumps(request) + "\n")
    server.stdin.flush()
    answer = json.loads(server.stdout.readline())
    if "error" in answer:
        sys.exit("qsoccer: " + answer["error"])
    return answer


rng = random.Random(1)
obs = ask({"cmd": "reset", "seed": 1, "minutes": minutes, "away": "rule"})
earned, decisions = {}, 0
while not obs["done"]:
    actions = {n: rng.choice(p["legal"]) for n, p in obs["decide"].items()}
    decisions += len(actions)
    obs = ask({"cmd": "step", "actions": actions})
    for n, r in obs["rewards"].items():
        earned[n] = earned.get(n, 0) + r
ask({"cmd": "close"})
server.wait()
home, away = obs["score"]
print(f"{decisions} decisions, rewards {sum(earned.values())}")
print(f"home {home} - {away} away")
