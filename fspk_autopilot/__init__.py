"""Plug-in participants that fly the aircraft from outside the seven sections, talking only
through topics: SCAS and DCS control laws (autopilot/scas, autopilot/dcs) and a scripted
pilot (cockpit/pilot). docs/write-your-own-control-law.md shows how to write another."""
