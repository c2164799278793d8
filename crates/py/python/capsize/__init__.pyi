from . import roll as roll

__version__: str
