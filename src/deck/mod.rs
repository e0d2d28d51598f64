//! The deck reader: card deck text -> validated `Model`, every error located.
