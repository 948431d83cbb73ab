, styunorm16 la0
- laye
