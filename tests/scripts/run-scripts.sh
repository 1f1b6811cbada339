#!/bin/sh
# placeholder until the script tests land
exit 0
