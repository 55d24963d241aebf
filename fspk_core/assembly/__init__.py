"""The assembly of an aircraft: its section implementations and plug-ins by kind
(`sections`, `plugins`), and a scenario's participants with their options and frame schedule
(`aircraft`). The only place section models are built, for the graph's nodes and for the
in-process loop alike (docs/architecture.md). No ROS.
"""
