"""Moved to :mod:`multigrasp.shards` (the shard format is shared by sim and train); this name
keeps old imports and running jobs working."""

from multigrasp.shards import *
from multigrasp.shards import __all__  # noqa: F401
