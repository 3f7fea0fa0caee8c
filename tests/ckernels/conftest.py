"""The C kernel tests use the session fixture ``cbuilt`` of tests/conftest.py; helpers
live in ck_helpers.py."""
