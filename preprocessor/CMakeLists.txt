# SPDX-License-Identifier: MIT
# Filled by the preprocessor issue.
