{ this is: [not, closed
