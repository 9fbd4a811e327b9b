within ArmTracking.Manipulators;
package Sources "Joint-space references for n joints"
end Sources;
