# A document that starts with a comma outside [...] or {...}: yaml-cpp used to loop forever.
, stylc: 1
