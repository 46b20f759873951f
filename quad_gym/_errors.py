"""Exception classes of quad_gym.

Every error the package raises is a :class:`QuadGymError` and also the builtin (or
Gymnasium) class users expect to catch:

* :class:`QuadGymInputError` (a :class:`ValueError`): an argument has the wrong shape,
  range or value; the message names it.
* :class:`QuadGymTypeError` (a :class:`TypeError`): an argument has the wrong type.
* :class:`QuadGymMemoryError` (a :class:`MemoryError`): what an argument asks for (``n``,
  ``num_envs``) cannot be allocated; the message gives the bytes needed.
* :class:`QuadGymBusyError` (a :class:`RuntimeError`): the object is in use by another
  thread (one object serves one thread at a time).
* :class:`QuadGymResetNeeded` (Gymnasium's ``ResetNeeded``): an env stepped before its
  first ``reset``.
* :class:`QuadGymClosedError` (Gymnasium's ``ClosedEnvironmentError``): an env used after
  ``close``.
* :class:`QuadGymInternalError` (a :class:`RuntimeError`): a bug inside the native core (a
  Rust panic caught at the boundary), never an interpreter abort.

docs/reliability.md lists which call raises what.
"""

from gymnasium.error import ClosedEnvironmentError, ResetNeeded


class QuadGymError(Exception):
    """Base class of all quad_gym errors."""


class QuadGymInputError(QuadGymError, ValueError):
    """An argument has the wrong shape, range or value; the message names it."""


class QuadGymTypeError(QuadGymError, TypeError):
    """An argument has the wrong type; the message names it."""


class QuadGymMemoryError(QuadGymError, MemoryError):
    """What an argument asks for cannot be allocated; the message names it and the bytes."""


class QuadGymBusyError(QuadGymError, RuntimeError):
    """The object is being used by another thread; one object serves one thread at a time."""


class QuadGymResetNeeded(QuadGymError, ResetNeeded):
    """An env was stepped before its first ``reset()``."""


class QuadGymClosedError(QuadGymError, ClosedEnvironmentError):
    """An env was used after ``close()``."""


class QuadGymInternalError(QuadGymError, RuntimeError):
    """A bug in the native core (a Rust panic caught at the boundary)."""
