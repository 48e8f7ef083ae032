# A ball hitch: a spherical joint at the trailer's front connector.
Name: Trailer hitch
Type: ChassisConnector
Template: ChassisConnectorHitch
