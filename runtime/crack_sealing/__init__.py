"""Crack sealing with mobile manipulators (paper 001): task curves, planning, control."""
