from typing import Any, Dict, Mapping, NamedTuple, Optional, Tuple, Union

MESSAGES: Tuple[str, ...]
DEFAULT_BASE_ID: int

class Frame(NamedTuple):
    id: int
    data: bytes
    fd: bool
    extended: bool

class Decoded(NamedTuple):
    msg: str
    node: int
    counter: int
    lost: int
    repeated: bool
    values: Dict[str, Any]

def encode(msg: Union[str, int], values: Mapping[str, Any], counter: int = ..., node: int = ...,
           base_id: int = ..., extended: bool = ...) -> Frame: ...

class Decoder:
    def __init__(self, base_id: int = ..., extended: bool = ..., node_mask: int = ...) -> None: ...
    def decode(self, id: int, data: bytes, fd: Optional[bool] = ..., extended: bool = ...,
               strict: bool = ...) -> Decoded: ...

def decode(id: int, data: bytes, fd: Optional[bool] = ..., extended: bool = ...,
           base_id: int = ...) -> Dict[str, Any]: ...
