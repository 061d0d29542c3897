"""The one error type of the replay writer: its message names the file and the problem."""


class ReplayError(Exception):
    pass
