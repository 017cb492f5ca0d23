// placeholder, replaced by the component implementation
