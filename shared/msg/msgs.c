/* Anchor for the static library that carries the idlc-generated type code. */
