"""The sessions stage: seeds and nuisance draws from the protocol hash (``seeds``), the
expansion of a session into run specs (``expand``), and the calibration and gate tables a
session spec embeds (``embedding``)."""
