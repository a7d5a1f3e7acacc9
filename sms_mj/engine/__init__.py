"""The MuJoCo engine: the native passive callback (:mod:`.native`, struct layout in
:mod:`._layout`), the deck excitation (:mod:`.deck`), physics accessors (:mod:`.physics`),
the time-step rule (:mod:`.timestep`), static and dynamic runs (:mod:`.simulate`) and natural
frequencies (:mod:`.modes`)."""
