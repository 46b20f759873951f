"""Exception classes of quad_gym.

Every error the package raises on bad input is a :class:`QuadGymError` and also the builtin
users expect to catch: :class:`QuadGymInputError` is a :class:`ValueError`,
:class:`QuadGymTypeError` a :class:`TypeError`. A bug inside the native core surfaces as
:class:`QuadGymInternalError` (a :class:`RuntimeError`), never as an interpreter abort.
"""


class QuadGymError(Exception):
    """Base class of all quad_gym errors."""


class QuadGymInputError(QuadGymError, ValueError):
    """An argument has the wrong shape, range or value; the message names it."""


class QuadGymTypeError(QuadGymError, TypeError):
    """An argument has the wrong type; the message names it."""


class QuadGymInternalError(QuadGymError, RuntimeError):
    """A bug in the native core (a Rust panic caught at the boundary)."""
