"""Helpers for scripting MaglevBridge.fmu with fmpy: ground-motion records and inputs."""
